# 3D-well (pro) extras: the validation and robustness tests read the shipped examples (io), CLI tests of
# `bhadyn statics` / `bhadyn modal` (label cli), and the statics benchmark (tools/bench).
foreach(target test_pro_validation test_pro_test)  # robustness_test.cpp reads the examples
  if(TARGET ${target})
    target_link_libraries(${target} PRIVATE bhadyn::io)
  endif()
endforeach()

# CLI tests (bhadyn_cli_test, tests/cli/cli_test.cmake: exit code and output together) on the
# shipped rotary pendulum example. The numbers are regression pins of the statics and modal
# results at about 0.1 % (bit side force 1 %: it is the small difference of the contact and
# weight terms and moves with the Newton tolerance); the physics of these models is validated
# in tests/pro/*_validation.cpp (docs/validation.md, "3D-well statics" and "3D-well modal").
set(_pro_example ${PROJECT_SOURCE_DIR}/examples/rotary-pendulum-12in.json)
set(_pro_env BHADYN_TOOL_LIBRARY=${PROJECT_SOURCE_DIR}/tool_library)
bhadyn_cli_test(cli.statics.text 0 ARGS statics ${_pro_example} ENV ${_pro_env}
                STDOUT "statics: ok.*Bit \\(force on the formation")
bhadyn_cli_test(cli.statics.json 0 ARGS statics ${_pro_example} --json - ENV ${_pro_env}
                JSON status = ok bit.side_force_n 129.2 131.8 bit.tilt_deg 0.01921 0.01940
                     hook_load_n 236240 236710)
bhadyn_cli_test(cli.statics.csv 0 ARGS statics ${_pro_example} --csv ${CMAKE_CURRENT_BINARY_DIR}/pro_csv
                ENV ${_pro_env}
                FILES ${CMAKE_CURRENT_BINARY_DIR}/pro_csv/statics_bit.csv
                      "Side force HS \\[klbf\\].*-0\\.029[0-9]*,"
                      ${CMAKE_CURRENT_BINARY_DIR}/pro_csv/statics_nodes.csv
                      "Distance from bit \\[ft\\],MD \\[ft\\].*0,8500,")
bhadyn_cli_test(cli.modal.json 0 ARGS modal ${_pro_example} --json - ENV ${_pro_env}
                # Regression pin (not validation; the 3D modal is validated against CalculiX in
                # tools/ccx): 0.17477 Hz since the contacts are held by their k -> inf limit
                # (issue 13 item 4; the penalty springs gave 0.16284 Hz), +-0.1 %.
                JSON status = ok statics.status = ok modes.0.kind = lateral
                     modes.0.frequency_hz 0.17460 0.17494 critical_speeds.0.multiple 1 1
                     critical_speeds.0.rpm 10.476 10.497)
bhadyn_cli_test(cli.statics.missing_case 2 ARGS statics ${PROJECT_SOURCE_DIR}/no-such-case.json
                STDERR "no-such-case.json: cannot open")

# Benchmark (not a test): build with `ninja bench_pro_statics`, run ./bench_pro_statics.
add_executable(bench_pro_statics EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/tools/bench/pro_statics_bench.cpp)
target_link_libraries(bench_pro_statics PRIVATE bhadyn::pro)
set_target_properties(bench_pro_statics PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
bhadyn_warnings(bench_pro_statics)

# `bhadyn torque-drag` on the rotary example (vertical hole, string to surface): regression pins of
# the four hook loads at 0.1 %; the torque-and-drag physics is validated in
# tests/pro/torque_drag_validation.cpp (docs/validation.md R6.3).
bhadyn_cli_test(cli.torque_drag.json 0 ARGS torque-drag ${_pro_example} --json - --threads 2 ENV ${_pro_env}
                JSON status = ok model_top_md_m 0 0
                     operations.0.operation = rotating_on_bottom operations.0.hook_load_n 868600 870400
                     operations.1.operation = rotating_off_bottom operations.1.hook_load_n 1001900 1004000
                     operations.2.operation = pick_up operations.2.hook_load_n 1006900 1008900
                     operations.3.operation = slack_off operations.3.hook_load_n 997000 999100)
# --model-top: the loads at the top of the 82 m statics model instead of surface (fast).
bhadyn_cli_test(cli.torque_drag.model_top 0 ARGS torque-drag ${_pro_example} --model-top ENV ${_pro_env}
                STDOUT "torque and drag: ok, loads at the model top, MD 7376.3 ft, bit at MD 8500 ft.Rotating weight 83.16 klbf; pick-up 83.47 klbf \\(drag 0.3059 klbf\\); slack-off 82.86 klbf.*pick-up +0 +83.5")

