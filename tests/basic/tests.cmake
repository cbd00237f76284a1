# CLI tests of `bhadyn critical-speeds` and `bhadyn lateral-map` (label cli), with the driver
# function bhadyn_cli_test (tests/cli/cli_test.cmake: exit code and output checked together).
# The verdicts are pinned, never `(INSIDE|outside)`; numbers are pinned as closed ranges of the
# JSON. The 124 m rotary BHA is the CalculiX cross-check case (tools/ccx, docs/validation.md), so
# its frequencies are regression pins of a validated model at the printed precision.
set(bhadyn_basic_data ${CMAKE_CURRENT_SOURCE_DIR}/basic/data)

# 124 m rotary BHA, WOB 15 klbf, top pinned at 406 ft, no foundation (set in the file): first
# lateral pair 0.1129 Hz (span above the top stabilizer), one row for the two planes.
bhadyn_cli_test(cli.critical_speeds.rotary 0 ARGS critical-speeds ${bhadyn_basic_data}/rotary_bha_120m.json
                STDOUT "Lateral supports at 0 ft 4 ft 25 ft 123 ft 406 ft.*Status: ok.*1,2 +0\\.113 +lateral +both \\(x2\\).*Critical rotary speeds.*Avoid bands \\(rpm\\):.*Coverage \\([0-9]+ modes.*complete up to 300 rpm for 1x.*Operating speed 120 rpm: INSIDE an avoid band")
# Coverage in JSON; pairs marked; the verdict, mode 1 (0.1129 Hz, both planes) and its 1x critical
# speed 60 f = 6.775 rpm pinned.
bhadyn_cli_test(cli.critical_speeds.coverage_json 0 ARGS critical-speeds ${bhadyn_basic_data}/rotary_bha_120m.json --json -
                STDOUT "\"pair_of\": 1,"
                JSON status = ok operating_verdict = in_band operating_rpm 119.999 120.001
                     required_rpm 294.11 294.12 coverage_rpm.1x 299.99 300.01
                     modes.0.frequency_hz 0.11285 0.11295 modes.1.frequency_hz 0.11285 0.11295
                     critical_speeds.0.excitation = 1x critical_speeds.0.rpm 6.771 6.778)
# A tiny mode cap: the operating speed is NOT CHECKED, never "outside the avoid bands".
bhadyn_cli_test(cli.critical_speeds.not_checked 0 ARGS critical-speeds ${bhadyn_basic_data}/rotary_bha_120m.json --modes 4 --max-modes 4
                STDOUT "INCOMPLETE: mode cap reached.*Operating speed 120 rpm: NOT CHECKED, modes cover only up to [0-9.]+ rpm \\(1x\\)")
bhadyn_cli_test(cli.critical_speeds.json 0 ARGS critical-speeds ${bhadyn_basic_data}/rotary_bha_120m.json --json -
                STDOUT "\"avoid_bands_rpm\": \\[.*\"critical_speeds\": \\[.*\"excitation\": \"1x\".*\"modes\": \\[.*\"frequency_hz\": 0\\.1129.*\"kind\": \"lateral\".*\"shape\": {.*\"status\": \"ok\"")
bhadyn_cli_test(cli.critical_speeds.si 0 ARGS critical-speeds ${bhadyn_basic_data}/rotary_bha_120m.json --units si --modes 4
                STDOUT "Straight-hole model: 123.7 m.*WOB 66.72 kN")
# Motor BHA in a 30 deg hole with 25 klbf: the pipe above the motor pad buckles without the q/r
# foundation (foundation off and the whole 146 ft BHA set in the file: status unstable, exit 3,
# the WOB in the display units); with it (automatic above 5 deg, or forced) the modes are found.
bhadyn_cli_test(cli.critical_speeds.buckled 3 ARGS critical-speeds ${bhadyn_basic_data}/motor_30deg_no_foundation.json
                STDERR "unstable \\(buckled: 2 negative eigenvalue\\(s\\) at WOB 25 klbf")
bhadyn_cli_test(cli.critical_speeds.foundation 0 ARGS critical-speeds ${bhadyn_cli_data}/cli_small_case.json --gravity-foundation
                STDOUT "gravity foundation q/r.*Mud motor: 145 rpm, 7 rotor lobes.*motor nutation.*Operating speed 80 rpm: INSIDE an avoid band")
bhadyn_cli_test(cli.critical_speeds.foundation_json 0 ARGS critical-speeds ${bhadyn_cli_data}/cli_small_case.json --gravity-foundation --json -
                JSON status = ok model.gravity_foundation = ON operating_verdict = in_band
                     modes.0.frequency_hz 1.5403 1.5419)
bhadyn_cli_test(cli.critical_speeds.foundation_auto 0 ARGS critical-speeds ${bhadyn_cli_data}/cli_small_case.json
                STDOUT "gravity foundation automatic: on \\(inclination 30 deg.*gravity foundation q/r")
# Near-vertical example: foundation off, the model ends at the tangency point above the string
# stabilizer; the motor nutation and 6x bit lines are listed with their coverage.
bhadyn_cli_test(cli.critical_speeds.tangency 0 ARGS critical-speeds ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json
                STDOUT "gravity foundation automatic: off.*model top at the first wall contact.*for 6x bit.*for motor nutation")
# buckling --fe prints the critical WOB in the display units (the SI message stays in JSON).
bhadyn_cli_test(cli.buckling.fe_display_units 0 ARGS buckling ${CMAKE_CURRENT_SOURCE_DIR}/data/basic/horizontal_dp_foundation.json --fe --units oilfield
                STDOUT "Status: ok \\(critical WOB 35\\.[0-9]+ klbf, linearised buckling")
bhadyn_cli_test(cli.lateral_map.rotary 0 ARGS lateral-map ${bhadyn_basic_data}/rotary_bha_120m.json
                STDOUT "FE buckling WOB .first lateral frequency reaches zero.: 41.04 klbf.*WOB \\[klbf\\] +Mode 1 \\[rpm\\]")
bhadyn_cli_test(cli.lateral_map.json 0 ARGS lateral-map ${bhadyn_basic_data}/rotary_bha_120m.json --json -
                JSON status = ok buckling_wob_n 182470 182650 points.0.wob_n 0 0
                     points.0.frequency_hz.0 0.14128 0.14142 points.0.critical_rpm.0 8.477 8.486)
bhadyn_cli_test(cli.critical_speeds.bad_modes 2 ARGS critical-speeds ${bhadyn_basic_data}/rotary_bha_120m.json --modes 0
                OUTPUT "--modes: Value 0 not in range 1 to 500")
set_tests_properties(cli.critical_speeds.tangency PROPERTIES
                     ENVIRONMENT BHADYN_TOOL_LIBRARY=${PROJECT_SOURCE_DIR}/tool_library)
