# Hand-run benchmark of the FE core and the straight-hole critical speeds (docs/performance.md).
add_executable(bhadyn_bench_fem bench_fem.cpp)
target_link_libraries(bhadyn_bench_fem PRIVATE bhadyn::basic bhadyn::io)
target_compile_definitions(bhadyn_bench_fem PRIVATE BHADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bhadyn_warnings(bhadyn_bench_fem)

# Hand-run benchmark of the forced response: a 200-point rpm sweep of a 120 m BHA
# (docs/theory/forced.md, target under 1 s).
add_executable(bhadyn_bench_forced bench_forced.cpp)
target_link_libraries(bhadyn_bench_forced PRIVATE bhadyn::pro bhadyn::report)
target_include_directories(bhadyn_bench_forced PRIVATE ${PROJECT_SOURCE_DIR}/tests/pro)
bhadyn_warnings(bhadyn_bench_forced)

# Hand-run benchmark of the time-domain simulation: real-time factor of the rotary pendulum
# example at 120 rpm for 30 m, 120 m and 500 m models (docs/performance.md).
add_executable(bhadyn_bench_simulate bench_simulate.cpp)
target_link_libraries(bhadyn_bench_simulate PRIVATE bhadyn::study bhadyn::io)
target_compile_definitions(bhadyn_bench_simulate PRIVATE BHADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bhadyn_warnings(bhadyn_bench_simulate)

# Hand-run benchmark of the 3D export: the ERD example to 4000 m with every tool joint, statics,
# scene and .glb (docs/performance.md, target scene + export under 1 s).
add_executable(bhadyn_bench_export3d bench_export3d.cpp)
target_link_libraries(bhadyn_bench_export3d PRIVATE bhadyn::scene bhadyn::io)
target_compile_definitions(bhadyn_bench_export3d PRIVATE BHADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bhadyn_warnings(bhadyn_bench_export3d)

# Hand-run benchmark of design sweeps: a 48-variant critical-speed sweep of the motor example
# on 1 thread and every core (issue 17, target under 2 s; docs/performance.md).
add_executable(bhadyn_bench_sweep bench_sweep.cpp)
target_link_libraries(bhadyn_bench_sweep PRIVATE bhadyn::study bhadyn::io)
target_compile_definitions(bhadyn_bench_sweep PRIVATE BHADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bhadyn_warnings(bhadyn_bench_sweep)

# Hand-run benchmark of the GUI's 3D view: ms per off-screen frame of the 4000 m string of
# bench_export3d (docs/performance.md).
if(BHADYN_BUILD_GUI)
  add_executable(bhadyn_bench_view3d bench_view3d.cpp)
  target_link_libraries(bhadyn_bench_view3d PRIVATE bhadyn::render bhadyn::io)
  target_compile_definitions(bhadyn_bench_view3d PRIVATE BHADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  bhadyn_warnings(bhadyn_bench_view3d)
endif()
