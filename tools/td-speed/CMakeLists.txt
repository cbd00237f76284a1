# Hand-run measurement of the time-domain simulation's speed (docs/performance.md, "Time domain"):
# real-time factor, steps, Newton iterations, factorisations and force evaluations per step.
add_executable(bhadyn_td_speed td_speed.cpp)
target_link_libraries(bhadyn_td_speed PRIVATE bhadyn::td bhadyn::io)
target_compile_definitions(bhadyn_td_speed PRIVATE BHADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bhadyn_warnings(bhadyn_td_speed)
