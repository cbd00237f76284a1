# GUI sessions (label gui): the real executable runs UI scripts off-screen (OSMesa) and in a real
# window under Xvfb; screenshots are checked by content with png_check (size, not blank, the plot
# series colour, text), never byte for byte. Plus the export command and the link-order probe.
add_executable(png_check ${CMAKE_CURRENT_LIST_DIR}/png_check.cpp)
target_include_directories(png_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(png_check PRIVATE bhadyn::render)
bhadyn_warnings(png_check)

# libOpenGL deliberately first: see link_order_probe.cpp.
add_executable(link_order_probe ${CMAKE_CURRENT_LIST_DIR}/link_order_probe.cpp)
target_link_libraries(link_order_probe PRIVATE OpenGL::GL bhadyn::render)
bhadyn_warnings(link_order_probe)
add_test(NAME gui.link_order_probe COMMAND link_order_probe)
set_tests_properties(gui.link_order_probe PROPERTIES LABELS gui)

set(gui_case ${CMAKE_CURRENT_SOURCE_DIR}/data/cli_small_case.json)
set(gui_out ${CMAKE_CURRENT_BINARY_DIR}/gui_out)
file(MAKE_DIRECTORY ${gui_out})
foreach(name session failing)
  file(READ ${CMAKE_CURRENT_LIST_DIR}/scripts/${name}.txt text)
  string(REPLACE "@CASE@" "${gui_case}" text "${text}")
  string(REPLACE "@OUT@" "${gui_out}/${name}_@MODE@.png" text "${text}")
  foreach(mode headless window)
    string(REPLACE "@MODE@" "${mode}" t "${text}")
    file(WRITE ${gui_out}/${name}_${mode}.txt "${t}")
  endforeach()
endforeach()

set(bhadyn_exe $<TARGET_FILE:bhadyn>)
# The window tests run bhadyn in a GLFW window on a virtual X server. Under the sanitizers
# (docs/reliability.md, S4) Mesa's software DRI driver is preloaded so that it stays mapped until
# exit: glfwTerminate unloads it, and LeakSanitizer then no longer sees the driver's static data,
# so two 56-byte blocks that only the driver's globals point to are reported as leaked from an
# "<unknown module>". Kept mapped, the driver's globals are scanned like any other library's and
# every leak of bhadyn's own code is still reported. The ASan runtime must come first.
set(xvfb_run "unset WAYLAND_DISPLAY && xvfb-run -a -s '-screen 0 1600x1000x24'")
if(BHADYN_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  find_file(BHADYN_SWRAST_DRI swrast_dri.so
            PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib/dri NO_DEFAULT_PATH)
  if(NOT BHADYN_SWRAST_DRI OR NOT EXISTS "${asan_runtime}")
    message(FATAL_ERROR "BHADYN_SANITIZE with the GUI: the window tests need Mesa's swrast_dri.so "
                        "(libgl1-mesa-dri) and the ASan runtime (${asan_runtime}); or configure "
                        "with -DBHADYN_BUILD_GUI=OFF")
  endif()
  string(APPEND xvfb_run " env LD_PRELOAD=${asan_runtime}:${BHADYN_SWRAST_DRI}")
endif()
set(png_check_exe $<TARGET_FILE:png_check>)
add_test(NAME gui.headless.session COMMAND bash -c
         "rm -f ${gui_out}/session_headless.png && ${bhadyn_exe} gui --headless --size 1280x800 --script ${gui_out}/session_headless.txt && ${png_check_exe} ${gui_out}/session_headless.png 1280 800")
add_test(NAME gui.window.xvfb_session COMMAND bash -c
         "rm -f ${gui_out}/session_window.png && ${xvfb_run} ${bhadyn_exe} gui --size 1280x800 --script ${gui_out}/session_window.txt && ${png_check_exe} ${gui_out}/session_window.png 1280 800")
# Exit code and message checked together (bhadyn_cli_test, tests/cli/cli_test.cmake).
bhadyn_cli_test(gui.no_display 1 EXE env
                ARGS -u DISPLAY -u WAYLAND_DISPLAY ${bhadyn_exe} gui ${gui_case}
                OUTPUT "no display.*--headless --script" LABELS gui)
bhadyn_cli_test(gui.headless.failing_line 1 ARGS gui --headless --script ${gui_out}/failing_headless.txt
                OUTPUT "line 4: click \"There is no such button\": no widget" LABELS gui)
foreach(plot well bha)
  add_test(NAME gui.render.${plot} COMMAND bash -c
           "${bhadyn_exe} render ${plot} ${gui_case} -o ${gui_out}/render_${plot}.png --size 1000x500 && ${png_check_exe} ${gui_out}/render_${plot}.png 1000 500")
endforeach()
bhadyn_cli_test(gui.render.unknown_plot 2 ARGS render no-such-plot ${gui_case} -o ${gui_out}/x.png
                OUTPUT "unknown plot 'no-such-plot': one of bha, well, mode-shapes, critical-speeds"
                LABELS gui)
set_tests_properties(gui.headless.session gui.window.xvfb_session gui.render.well gui.render.bha
                     PROPERTIES LABELS gui
                     ENVIRONMENT BHADYN_TOOL_LIBRARY=${CMAKE_CURRENT_SOURCE_DIR}/data/no_library)

# The main example (examples/rotary-pendulum-12in.json, with the real tool library): click
# "Critical speeds" headless and in a window under Xvfb; the table drawn on screen must equal the
# CLI's JSON (table_check) and the screenshot must hold the plots (lateral blue, axial vermillion
# of the critical-speed stems, the avoid bands) and text.
add_executable(table_check ${CMAKE_CURRENT_LIST_DIR}/table_check.cpp)
target_link_libraries(table_check PRIVATE nlohmann_json::nlohmann_json)
bhadyn_warnings(table_check)
set(example_case ${PROJECT_SOURCE_DIR}/examples/rotary-pendulum-12in.json)
set(example_env BHADYN_TOOL_LIBRARY=${PROJECT_SOURCE_DIR}/tool_library)
file(READ ${CMAKE_CURRENT_LIST_DIR}/scripts/critical_speeds.txt text)
string(REPLACE "@CASE@" "${example_case}" text "${text}")
foreach(mode headless window)
  string(REPLACE "@OUT@" "${gui_out}/critical_speeds_${mode}.png" t "${text}")
  string(REPLACE "@TABLE@" "${gui_out}/critical_speeds_${mode}.tsv" t "${t}")
  file(WRITE ${gui_out}/critical_speeds_${mode}.txt "${t}")
endforeach()
set(table_check_exe $<TARGET_FILE:table_check>)
set(cs_json ${gui_out}/critical_speeds_cli.json)
set(cs_png_checks "series:0:300 series:1:30 band:2000")
add_test(NAME gui.headless.critical_speeds COMMAND bash -c
         "rm -f ${gui_out}/critical_speeds_headless.png ${gui_out}/critical_speeds_headless.tsv && ${bhadyn_exe} critical-speeds ${example_case} --json ${cs_json} > /dev/null && ${bhadyn_exe} gui --headless --size 1280x800 --script ${gui_out}/critical_speeds_headless.txt && ${table_check_exe} ${gui_out}/critical_speeds_headless.tsv ${cs_json} && ${png_check_exe} ${gui_out}/critical_speeds_headless.png 1280 800 ${cs_png_checks}")
add_test(NAME gui.window.xvfb_critical_speeds COMMAND bash -c
         "rm -f ${gui_out}/critical_speeds_window.png ${gui_out}/critical_speeds_window.tsv && ${bhadyn_exe} critical-speeds ${example_case} --json ${cs_json}.w > /dev/null && ${xvfb_run} ${bhadyn_exe} gui --size 1280x800 --script ${gui_out}/critical_speeds_window.txt && ${table_check_exe} ${gui_out}/critical_speeds_window.tsv ${cs_json}.w && ${png_check_exe} ${gui_out}/critical_speeds_window.png 1280 800 ${cs_png_checks}")
set_tests_properties(gui.headless.critical_speeds gui.window.xvfb_critical_speeds PROPERTIES
                     LABELS gui ENVIRONMENT ${example_env} TIMEOUT 600)

# "Forced response" on the motor example, headless: the resonance-curve table on screen must equal
# `bhadyn forced CASE --json` row by row and at the peak (forced_table_check); the screenshot must
# hold the resonance curve and the profile (series blue) and the operating line (green).
add_executable(forced_table_check ${CMAKE_CURRENT_LIST_DIR}/forced_table_check.cpp)
target_link_libraries(forced_table_check PRIVATE nlohmann_json::nlohmann_json)
bhadyn_warnings(forced_table_check)
set(forced_case ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json)
file(READ ${CMAKE_CURRENT_LIST_DIR}/scripts/forced_response.txt text)
string(REPLACE "@CASE@" "${forced_case}" text "${text}")
string(REPLACE "@OUT@" "${gui_out}/forced_response_headless.png" text "${text}")
string(REPLACE "@TABLE@" "${gui_out}/forced_response_headless.tsv" text "${text}")
file(WRITE ${gui_out}/forced_response_headless.txt "${text}")
set(forced_json ${gui_out}/forced_cli.json)
set(forced_table_check_exe $<TARGET_FILE:forced_table_check>)
add_test(NAME gui.headless.forced_response COMMAND bash -c
         "rm -f ${gui_out}/forced_response_headless.png ${gui_out}/forced_response_headless.tsv && ${bhadyn_exe} forced ${forced_case} --no-profiles --json ${forced_json} > /dev/null && ${bhadyn_exe} gui --headless --size 1280x800 --script ${gui_out}/forced_response_headless.txt && ${forced_table_check_exe} ${gui_out}/forced_response_headless.tsv ${forced_json} && ${png_check_exe} ${gui_out}/forced_response_headless.png 1280 800 series:0:600 series:2:50")
set_tests_properties(gui.headless.forced_response PROPERTIES LABELS gui
                     ENVIRONMENT ${example_env} TIMEOUT 600)

# Every plot of the catalogue exported from the main example, checked by content: the colours
# its series must show (lateral blue; NATFREQ axial vermillion and torsional green; bands).
set(checks_mode-shapes "series:0:300 series:1:300")
set(checks_critical-speeds "series:0:300 band:5000")
set(checks_lateral-map "series:0:300 series:1:300 series:2:300")
set(checks_natfreq "series:1:300 series:2:300 band:5000")
set(checks_buckling "series:0:300 series:3:100 series:4:300")
set(checks_snaking "series:0:100 series:1:100")
set(checks_well "series:0:300")
set(checks_bha "series:0:300 series:3:20")
set(checks_bending-moment "series:0:300 series:1:100")
set(checks_statics-modes "series:0:300")
foreach(plot mode-shapes critical-speeds lateral-map natfreq buckling snaking well bha bending-moment
        statics-modes)
  add_test(NAME gui.render.example.${plot} COMMAND bash -c
           "${bhadyn_exe} render ${plot} ${example_case} -o ${gui_out}/example_${plot}.png --size 1100x480 && ${png_check_exe} ${gui_out}/example_${plot}.png 1100 480 ${checks_${plot}}")
  set_tests_properties(gui.render.example.${plot} PROPERTIES LABELS gui ENVIRONMENT ${example_env}
                       TIMEOUT 600)
endforeach()
# The forced-response plots on the motor example (the rotary example has no excitation): the
# resonance curve (blue) with the operating line (green), the profile along the BHA at a chosen
# rpm, the rpm x WOB map (cells of the colour scale; about a minute: 21 WOB x 161 rpm).
set(motor_case ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json)
set(checks_resonance-curve "series:0:300 series:2:25")
set(checks_dynamic-bending-moment "series:0:300")
set(args_dynamic-bending-moment "--rpm 150")
set(checks_forced-map "heat:20000")
foreach(plot resonance-curve dynamic-bending-moment forced-map)
  add_test(NAME gui.render.example.${plot} COMMAND bash -c
           "${bhadyn_exe} render ${plot} ${motor_case} -o ${gui_out}/example_${plot}.png --size 1100x480 ${args_${plot}} && ${png_check_exe} ${gui_out}/example_${plot}.png 1100 480 ${checks_${plot}}")
  set_tests_properties(gui.render.example.${plot} PROPERTIES LABELS gui ENVIRONMENT ${example_env}
                       TIMEOUT 600)
endforeach()
# The forced map is over 10 min under the sanitizers; there the map builder and its plot are run
# by ForcedPlots.MapCellsAreTheMapResult and ForcedCli.ForcedMapJson on coarser grids.
set_property(TEST gui.render.example.forced-map APPEND PROPERTY LABELS slow)
bhadyn_cli_test(gui.render.rpm_other_plot 2 ARGS render bha ${motor_case} -o ${gui_out}/x.png --rpm 100
                OUTPUT "--rpm: only for the dynamic-bending-moment plot" LABELS gui ENV ${example_env})
# The gallery: every plot in one window, on the example (label slow: about a minute here, over
# 10 min under the sanitizers, most of it the forced map of 21 statics solves) and on the
# 4-component CLI case (the same GUI code in a few seconds, also under the sanitizers).
function(bhadyn_gallery_test name tag case labels)
  set(png ${gui_out}/gallery_${tag}.png)
  file(WRITE ${gui_out}/gallery_${tag}.txt "open ${case}\ntab \"Gallery\"\nclick \"Build gallery\"\nwait\nexpect \"Gallery: \"\nexpect \"render bending-moment\"\nexpect-not \"failed\"\nscreenshot ${png}\n")
  add_test(NAME ${name} COMMAND bash -c
           "rm -f ${png} && ${bhadyn_exe} gui --headless --size 1280x900 --script ${gui_out}/gallery_${tag}.txt && ${png_check_exe} ${png} 1280 900")
  set_tests_properties(${name} PROPERTIES LABELS "${labels}" ENVIRONMENT ${example_env}
                       TIMEOUT 600)
endfunction()
bhadyn_gallery_test(gui.headless.gallery example ${example_case} "gui;slow")
bhadyn_gallery_test(gui.headless.gallery_small_case small_case ${gui_case} gui)
