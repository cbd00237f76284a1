# GUI sessions (label gui): the real executable runs UI scripts off-screen (OSMesa) and in a real
# window under Xvfb; screenshots are checked by content with png_check, never byte for byte: the
# size, not blank, text, and geometric checks through the data -> pixel transform of each plot
# (FILE.png.layout, written by `screenshot` and `render --layout`): a plotted value must appear
# at its pixel. The expected values and their sources are in docs/validation.md, "PNG tests".
# Plus the export command and the link-order probe.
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
# The small case in ft and in: the well builds 0 -> 30 deg over 3000-4000 ft MD at azimuth 120
# deg, then holds to 10000 ft (minimum curvature by hand: R = 1909.86 ft; end of build VS 255.89,
# TVD 3954.93 ft; 7000 ft MD: VS 1755.89, TVD 6553.01, east 1520.64, north -877.94 ft; bit VS 3255.89,
# TVD 9151.08 ft). The BHA:
# bit 8.5 in over 0-1 ft, motor 6.75 in over 1-26 ft with an 8.375 in blade at 3.5 ft, MWD 6.75 in
# over 26-56 ft, collar 6.5 in over 56-146 ft.
set(small_checks_well "at:0:0:0:0 at:0:0:0:3000 at:0:0:255.89:3954.93 at:0:0:3255.89:9151.08 at:0:0:1755.89:6553.01 at:1:0:1520.64:-877.94 not-at:0:0:1755.89:6300")
set(small_checks_bha "at:0:0:0.5:8.5 at:0:0:13.5:6.75 at:0:0:41:6.75 at:0:0:101:6.5 at:0:3:3.5:8.375 not-at:0:0:101:6.75 xtick:0:100")
foreach(plot well bha)
  add_test(NAME gui.render.${plot} COMMAND bash -c
           "rm -f ${gui_out}/render_${plot}.png.layout && ${bhadyn_exe} render ${plot} ${gui_case} -o ${gui_out}/render_${plot}.png --size 1000x500 --layout ${gui_out}/render_${plot}.png.layout && ${png_check_exe} ${gui_out}/render_${plot}.png 1000 500 ${small_checks_${plot}}")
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
# The critical-speed chart (the first plot of the result) as in gui.render.example.critical-speeds.
set(cs_png_checks "at:0:0:25.23:0.4206 at:0:0:88.56:1.476 at:0:0:268.4:4.473 at:0:2:237.4:11.87 xband:0:75.28:101.8 xtick:0:100")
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
# The resonance curve (first plot) at the values of gui.render.example.resonance-curve, the
# profile moved to 150 rpm through 14389 ft.lbf at 47.125 ft.
set(forced_png_checks "at:0:0:20:33893 at:0:0:100:34138 not-at:0:0:100:40000 at:1:0:47.125:14389")
set(forced_table_check_exe $<TARGET_FILE:forced_table_check>)
add_test(NAME gui.headless.forced_response COMMAND bash -c
         "rm -f ${gui_out}/forced_response_headless.png ${gui_out}/forced_response_headless.tsv && ${bhadyn_exe} forced ${forced_case} --no-profiles --json ${forced_json} > /dev/null && ${bhadyn_exe} gui --headless --size 1280x800 --script ${gui_out}/forced_response_headless.txt && ${forced_table_check_exe} ${gui_out}/forced_response_headless.tsv ${forced_json} && ${png_check_exe} ${gui_out}/forced_response_headless.png 1280 800 ${forced_png_checks}")
set_tests_properties(gui.headless.forced_response PROPERTIES LABELS gui
                     ENVIRONMENT ${example_env} TIMEOUT 600)

# Every plot of the catalogue exported from the main example, checked geometrically: values of
# the example's results as the CLI prints them (`critical-speeds`, `natfreq`, `buckling`,
# `snaking`, `statics`, `modal` on examples/rotary-pendulum-12in.json; docs/validation.md, "PNG
# tests") must appear at their pixels in their series' colours, bands between their edges,
# ticks at their axis values. COLOR is the palette index: lateral 0 (blue), axial 1 (vermillion),
# torsional 2 (green); a shift of about 1 % of an axis moves a value off its pixel.
set(checks_mode-shapes "at:0:0:195.836:0.5893 at:0:1:51.516:0.6077 at:0:2:153.518:0.6151 at:0:3:151.890:0.6042 at:0:1:69.70:0:6 at:0:2:107.7:0:6 at:0:3:107.7:0:6 at:0:0:215.4:0:6 xtick:0:100")
set(checks_critical-speeds "at:0:0:25.23:0.4206 at:0:0:55.32:0.9221 at:0:0:88.56:1.476 at:0:0:176.0:2.934 at:0:0:203.1:3.385 at:0:0:268.4:4.473 at:0:2:237.4:11.87 at:0:0:88.56:0.738 not-at:0:0:92:1.476 xband:0:21.45:29.02 xband:0:47.03:63.62 xband:0:75.28:101.8 xband:0:149.6:308.6 xtick:0:0 xtick:0:100 xtick:0:300 ytick:0:0 ytick:0:10")
set(checks_lateral-map "at:0:0:30:25.23 at:0:1:30:55.32 at:0:2:30:88.56 not-at:0:0:30:28 xtick:0:0 xtick:0:50 ytick:0:0 ytick:0:100")
set(checks_natfreq "at:0:1:5.94:4.2322 at:0:1:2.94:1.7781 at:0:2:6.06:2.9701 at:0:2:1.06:0.17975 at:1:1:253.93:4.2322 at:1:1:204.47:3.4078 at:1:2:178.20:2.9701 at:1:2:143.18:2.3863 xtick:1:0 xtick:1:100")
set(checks_buckling "at:0:0:0:30.00 at:0:0:390.2:-20.29 at:0:0:853.7:-47.95 at:1:4:0:0 at:1:4:69.70:0 at:1:4:107.7:0 xtick:0:0 xtick:0:4000")
set(checks_snaking "at:0:1:16.47:8.087 at:0:1:19.77:7.477 at:0:1:21.42:7.105 xtick:0:0 xtick:0:50")
set(checks_well "at:0:0:0:0 at:1:0:0:0 xtick:0:0")
set(checks_bha "at:0:0:0.6:12.25 at:0:0:35:8 at:0:0:250:8 at:0:0:700:5")
set(checks_bending-moment "at:0:0:107.7:3099.4 at:0:0:300.46:144.98 at:1:1:107.7:0.1726 at:1:1:69.70:0.003734 at:2:0:300.46:2.1251 at:2:0:700.11:2.8753")
set(checks_statics-modes "at:0:0:416.200:0.6009 at:0:1:767.102:0.5999 at:1:0:10.486:0.17477 at:1:0:13.422:0.22370 at:1:0:15.972:0.26619 at:1:1:17.726:0.88632 xtick:1:0 xtick:1:100")
foreach(plot mode-shapes critical-speeds lateral-map natfreq buckling snaking well bha bending-moment
        statics-modes)
  add_test(NAME gui.render.example.${plot} COMMAND bash -c
           "rm -f ${gui_out}/example_${plot}.png.layout && ${bhadyn_exe} render ${plot} ${example_case} -o ${gui_out}/example_${plot}.png --size 1100x480 --layout ${gui_out}/example_${plot}.png.layout && ${png_check_exe} ${gui_out}/example_${plot}.png 1100 480 ${checks_${plot}}")
  set_tests_properties(gui.render.example.${plot} PROPERTIES LABELS gui ENVIRONMENT ${example_env}
                       TIMEOUT 600)
endforeach()
# The forced-response plots on the motor example (the rotary example has no excitation): the
# resonance curve (blue) with the operating line (green), the profile along the BHA at a chosen
# rpm, the rpm x WOB map (cells of the colour scale; about a minute: 21 WOB x 161 rpm).
set(motor_case ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json)
# Values of `bhadyn forced` on the motor example (resonance table, ft.lbf): 33893 at 20 rpm, 35045
# at 63, 34138 at 100, 27115 at 150, 29479 at 170 rpm; operating 50 rpm (the peak, 88483 at 68 rpm,
# lies under its annotation dot). The 150 rpm profile (`forced --rpm 150:150:1 --json`): 14389
# ft.lbf at 47.125 ft, 7281 at 124.605 ft, 3362 at 302.473 ft (its maximum 27115 at 3 ft is drawn
# as a dot above the nodal curve, so it is not a point of the curve).
set(checks_resonance-curve "at:0:0:20:33893 at:0:0:100:34138 at:0:0:150:27115 at:0:0:63:35045 at:0:0:170:29479 not-at:0:0:100:40000 xline:0:2:50 xtick:0:100")
set(checks_dynamic-bending-moment "at:0:0:47.125:14389 at:0:0:124.605:7281 at:0:0:302.473:3362 not-at:0:0:124.605:4500 xtick:0:200")
set(args_dynamic-bending-moment "--rpm 150")
set(checks_forced-map "heat:20000")
foreach(plot resonance-curve dynamic-bending-moment forced-map)
  add_test(NAME gui.render.example.${plot} COMMAND bash -c
           "rm -f ${gui_out}/example_${plot}.png.layout && ${bhadyn_exe} render ${plot} ${motor_case} -o ${gui_out}/example_${plot}.png --size 1100x480 ${args_${plot}} --layout ${gui_out}/example_${plot}.png.layout && ${png_check_exe} ${gui_out}/example_${plot}.png 1100 480 ${checks_${plot}}")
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

# The 3D view (issue 18): exported headless by `render 3d-view` and driven by a GUI script; the
# geometry is checked in pixels by scene_view_test.cpp (docs/validation.md, "3D view PNG").
set(erd_case ${PROJECT_SOURCE_DIR}/examples/horizontal-erd-8.5in.json)
add_test(NAME gui.render.3d_view_uphole COMMAND bash -c
         "rm -f ${gui_out}/3d_view_uphole.png && ${bhadyn_exe} render 3d-view ${erd_case} --view uphole --size 1000x600 -o ${gui_out}/3d_view_uphole.png && ${png_check_exe} ${gui_out}/3d_view_uphole.png 1000 600")
set_tests_properties(gui.render.3d_view_uphole PROPERTIES LABELS gui)
bhadyn_cli_test(gui.render.3d_view_unknown_view 2
                ARGS render 3d-view ${erd_case} --view sideways -o ${gui_out}/x.png
                OUTPUT "--view: expected side, high-side, uphole, downhole, got 'sideways'"
                LABELS gui)
file(WRITE ${gui_out}/3d_view_session.txt
     "open ${erd_case}\ntab \"3D view\"\nclick \"Solve\"\nexpect \"radial exaggeration 1 x\"\nset 3d.view uphole\nset 3d.exaggeration 20\nexpect \"radial exaggeration 20 x\"\nexpect \"Cross-section at MD\"\nscreenshot ${gui_out}/3d_view_session.png\n")
add_test(NAME gui.headless.3d_view COMMAND bash -c
         "rm -f ${gui_out}/3d_view_session.png && ${bhadyn_exe} gui --headless --size 1280x800 --script ${gui_out}/3d_view_session.txt && ${png_check_exe} ${gui_out}/3d_view_session.png 1280 800")
set_tests_properties(gui.headless.3d_view PROPERTIES LABELS gui)
# The same in a real GLFW window under Xvfb (its own GL context, with a depth buffer).
string(REPLACE "3d_view_session.png" "3d_view_window.png" window_3d_script
       "open ${erd_case}\ntab \"3D view\"\nclick \"Solve\"\nset 3d.view uphole\nexpect \"radial exaggeration 1 x\"\nscreenshot ${gui_out}/3d_view_session.png\n")
file(WRITE ${gui_out}/3d_view_window.txt "${window_3d_script}")
add_test(NAME gui.window.xvfb_3d_view COMMAND bash -c
         "rm -f ${gui_out}/3d_view_window.png && ${xvfb_run} ${bhadyn_exe} gui --size 1280x800 --script ${gui_out}/3d_view_window.txt && ${png_check_exe} ${gui_out}/3d_view_window.png 1280 800")
set_tests_properties(gui.window.xvfb_3d_view PROPERTIES LABELS gui)
# A mode in the 3D view: frames, the frame in the caption (the motor example's mode 1).
set(motor_case_3d ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json)
file(WRITE ${gui_out}/3d_view_mode.txt
     "open ${motor_case_3d}\ntab \"3D view\"\nset 3d.state \"mode N\"\nset 3d.mode 1\nclick \"Solve\"\nexpect \"3D view: solved\"\nset 3d.frame 3\nset 3d.view uphole\nscreenshot ${gui_out}/3d_view_mode.png\n")
add_test(NAME gui.headless.3d_view_mode COMMAND bash -c
         "rm -f ${gui_out}/3d_view_mode.png && ${bhadyn_exe} gui --headless --size 1280x800 --script ${gui_out}/3d_view_mode.txt && ${png_check_exe} ${gui_out}/3d_view_mode.png 1280 800")
set_tests_properties(gui.headless.3d_view_mode PROPERTIES LABELS gui ENVIRONMENT ${example_env})

# File > Export report (issue 19), headless on the small case: the dialog writes a PDF whose text
# holds the critical-speed table and whose pages all render, the status line says so, and the GUI
# draws on afterwards (the report's plots use an ImGui and GL context of their own).
set(report_pdf ${gui_out}/gui_report.pdf)
file(WRITE ${gui_out}/export_report.txt "open ${gui_case}\nclick \"Export report...\"\nset \"report path\" \"${report_pdf}\"\nclick \"Export\"\nexpect \"Report: wrote\"\nexpect-not \"Error\"\ntab \"Analysis\"\nclick \"Check study\"\nwait\nexpect \"Study check: valid\"\nscreenshot ${gui_out}/export_report.png\n")
add_test(NAME gui.headless.export_report COMMAND bash -c
         "rm -f ${report_pdf} ${gui_out}/export_report.png && ${bhadyn_exe} gui --headless --size 1280x800 --script ${gui_out}/export_report.txt && pdftotext -layout ${report_pdf} - | grep -q 'Critical rotary speeds' && pdftoppm -png -r 20 ${report_pdf} ${gui_out}/gui_report_page && ${png_check_exe} ${gui_out}/export_report.png 1280 800")
# The same in a window under Xvfb: after the report's off-screen plots the window must draw again
# (WindowDriver::frame rebinds its GLX context; without it the screenshot is black).
file(WRITE ${gui_out}/export_report_window.txt "open ${gui_case}\nclick \"Export report...\"\nset \"report path\" \"${gui_out}/gui_report_window.pdf\"\nclick \"Export\"\nexpect \"Report: wrote\"\ntab \"Analysis\"\nclick \"Check study\"\nwait\nexpect \"Study check: valid\"\nscreenshot ${gui_out}/export_report_window.png\n")
add_test(NAME gui.window.xvfb_export_report COMMAND bash -c
         "rm -f ${gui_out}/gui_report_window.pdf ${gui_out}/export_report_window.png && ${xvfb_run} ${bhadyn_exe} gui --size 1280x800 --script ${gui_out}/export_report_window.txt && test -s ${gui_out}/gui_report_window.pdf && ${png_check_exe} ${gui_out}/export_report_window.png 1280 800")
# A bad report path: the error is on the status line, nothing is written.
file(WRITE ${gui_out}/export_report_bad.txt "open ${gui_case}\nclick \"Export report...\"\nset \"report path\" \"${gui_out}/report.docx\"\nclick \"Export\"\nexpect \"expected a .html or .pdf file\"\n")
add_test(NAME gui.headless.export_report_bad_path COMMAND bash -c
         "${bhadyn_exe} gui --headless --size 1280x800 --script ${gui_out}/export_report_bad.txt && test ! -e ${gui_out}/report.docx")
# File > Open of WITSML files (issue 19): the four files of tests/data/witsml open as one unsaved
# case, the "WITSML import" window lists what was mapped and skipped, and the case checks valid.
set(witsml_dir ${CMAKE_CURRENT_SOURCE_DIR}/data/witsml)
file(WRITE ${gui_out}/open_witsml.txt "open \"${witsml_dir}/trajectory.xml; ${witsml_dir}/tubular.xml; ${witsml_dir}/wbgeometry.xml; ${witsml_dir}/bharun.xml\"\nexpect \"Imported WITSML trajectory.xml, tubular.xml, wbgeometry.xml, bharun.xml\"\nexpect \"trajectory: 5 survey stations\"\nexpect \"wbGeometry: 2 hole sections\"\nexpect \"Skipped (not used by bhadyn):\"\nexpect \"trajectory/trajectoryStation[*]/corUsed\"\nexpect \"[modified]\"\nexpect \"4 components\"\ntab \"Analysis\"\nclick \"Check study\"\nwait\nexpect \"Study check: valid\"\n")
add_test(NAME gui.headless.open_witsml COMMAND ${bhadyn_exe} gui --headless --size 1280x800
         --script ${gui_out}/open_witsml.txt)
# A single WITSML file is not a case: the import's error is on the status line.
file(WRITE ${gui_out}/open_witsml_alone.txt "open \"${witsml_dir}/tubular.xml\"\n")
bhadyn_cli_test(gui.headless.open_witsml_alone 1
                ARGS gui --headless --size 1280x800 --script ${gui_out}/open_witsml_alone.txt
                OUTPUT "cannot import WITSML: .*no trajectoryStation in the files" LABELS gui)
set_tests_properties(gui.headless.export_report gui.window.xvfb_export_report
                     gui.headless.export_report_bad_path
                     gui.headless.open_witsml PROPERTIES LABELS gui ENVIRONMENT ${example_env}
                     TIMEOUT 600)
