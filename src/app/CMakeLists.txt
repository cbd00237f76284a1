# The bhadyn executable: the CLI and the GUI entry. Each command lives in its own cmd_*.cpp and
# registers itself with the command registry (commands.hpp), so adding one needs no shared edit.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT BHADYN_BUILD_GUI)
  # gui, render and their services need the render / gui layers.
  list(FILTER app_sources EXCLUDE REGEX "/(cmd_gui|cmd_render|cmd_report|gui_services)\\.cpp$")
endif()
add_executable(bhadyn ${app_sources})
set_target_properties(bhadyn PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(bhadyn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bhadyn PRIVATE bhadyn::study bhadyn::report bhadyn::scene bhadyn::witsml CLI11::CLI11)
if(BHADYN_BUILD_GUI)
  target_link_libraries(bhadyn PRIVATE bhadyn::gui bhadyn::publish)
  target_compile_definitions(bhadyn PRIVATE BHADYN_HAVE_GUI=1)
endif()
bhadyn_warnings(bhadyn)
