# CLI tests of `bhadyn check` and `bhadyn survey` (label cli): they run the real executable on
# small files in tests/data and check the exit code and what is printed.
# bhadyn_cli_test: tests/cli/cli_test.cmake (exit code and output checked together).

bhadyn_cli_test(cli.check.small_case 0 ARGS check ${bhadyn_cli_data}/cli_small_case.json
                STDOUT "mud_motor +6 3/4 in motor.*TVD at bit: +9151.1 ft.*OK: the case is valid")
bhadyn_cli_test(cli.check.si_units 0 ARGS check ${bhadyn_cli_data}/cli_small_case.json --units si
                STDOUT "OD \\[mm\\].*215.90")
bhadyn_cli_test(cli.check.json 0 ARGS check ${bhadyn_cli_data}/cli_small_case.json --json -
                STDOUT "\"tvd_at_bit_m\": 2789\\.2498.*\"valid\": true")
bhadyn_cli_test(cli.check.bad_od 2 ARGS check ${bhadyn_cli_data}/cli_bad_od_case.json
                STDERR "cli_bad_od_case.json: bha\\[3\\]\\.od: 9 in is larger than the hole, 8.5 in")
bhadyn_cli_test(cli.check.missing_file 2 ARGS check ${bhadyn_cli_data}/does_not_exist.json
                STDERR "does_not_exist.json: cannot open")
# Survey: 1000 ft vertical, then 3 deg/100 ft to 30 deg: the build radius is 1909.86 ft, so the
# end of the build is at TVD 1000 + R sin 30 = 1954.93 ft and 180.93 ft north and east.
bhadyn_cli_test(cli.survey.csv 0 ARGS survey ${bhadyn_cli_data}/cli_survey.csv
                STDOUT "2000.000 +30.000 +45.000 +1954.930 +180.93 +180.93 +3.000")
bhadyn_cli_test(cli.survey.json 0 ARGS survey ${bhadyn_cli_data}/cli_survey.csv --json -
                STDOUT "\"stations\".*\"dls_deg_per_30m\": 2.95.*\"tvd_m\": 595\\.86")
bhadyn_cli_test(cli.survey.case_file 0 ARGS survey ${bhadyn_cli_data}/cli_small_case.json
                STDOUT "10000.00 +30.000 +120.00 +9151.08")
bhadyn_cli_test(cli.survey.bad_csv 2 ARGS survey ${bhadyn_cli_data}/cli_bad_survey.csv
                STDERR "cli_bad_survey.csv: line 4, column md_ft: measured depth 900 ft does not increase")

# `bhadyn lateral-map --forced` is the forced map of `bhadyn forced-map` (same JSON, key by key),
# and the plain `bhadyn lateral-map` is still the lateral vibration map (compare_forced_map.cmake).
# Shipped motor example on a coarse grid (4 WOB x 9 rpm cells, a few seconds).
add_test(NAME cli.lateral_map.forced_equals_forced_map
         COMMAND ${CMAKE_COMMAND} -DBHADYN=$<TARGET_FILE:bhadyn>
                 -DCASE=${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json
                 "-DARGS=--rpm|20:180:20|--wob|40:160:40|--threshold|40000"
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/forced_map_cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/app/compare_forced_map.cmake)
# Label slow: 15 s here, 200 s under the sanitizers (8 statics solves); there both commands are
# run by cli.lateral_map.forced_text / forced_csv and ForcedCli.ForcedMapJson.
set_tests_properties(cli.lateral_map.forced_equals_forced_map PROPERTIES LABELS "cli;slow"
                     TIMEOUT 300 ENVIRONMENT BHADYN_TOOL_LIBRARY=${PROJECT_SOURCE_DIR}/tool_library)
bhadyn_cli_test(cli.lateral_map.forced_text 0 ARGS lateral-map
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json --forced
                --rpm 60:120:60 --wob 40:80:40
                STDOUT "forced map: outside the model's validity: the linear response is an upper bound in every cell.*String rpm x wob: 2 x 2 cells.*Max dynamic bending moment \\[ft.lbf\\], rows WOB \\[klbf\\], columns string rpm")
bhadyn_cli_test(cli.lateral_map.forced_csv 0 ARGS lateral-map
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json --forced
                --rpm 60:120:60 --wob 40:80:40 --csv ${CMAKE_CURRENT_BINARY_DIR}/forced_map_cli_csv
                FILES ${CMAKE_CURRENT_BINARY_DIR}/forced_map_cli_csv/forced_map.csv
                      "WOB \\[klbf\\],String speed \\[rpm\\],Max dyn. bending moment \\[ft.lbf\\].*8\\.99[0-9]*,60(\\.0+)?,[0-9.]+,[0-9.]+,[a-z]+.*17\\.98[0-9]*,120(\\.0+)?,")
bhadyn_cli_test(cli.lateral_map.forced_option_alone 2 ARGS lateral-map
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json --threshold 3
                STDERR "--threshold requires --forced")
set_tests_properties(cli.lateral_map.forced_text cli.lateral_map.forced_csv PROPERTIES
                     ENVIRONMENT BHADYN_TOOL_LIBRARY=${PROJECT_SOURCE_DIR}/tool_library)

# `bhadyn simulate` (issue 14) on the shipped rotary pendulum example (three named sensors) and on
# small bad cases. The SIGINT run and the HDF5 read-back are gtests: tests/report/simulate_cli_test.cpp.
set(bhadyn_rotary_example ${PROJECT_SOURCE_DIR}/examples/rotary-pendulum-12in.json)
set(bhadyn_simulate_out ${CMAKE_CURRENT_BINARY_DIR}/simulate_cli)
bhadyn_cli_test(cli.simulate.bad_duration 2 ARGS simulate ${bhadyn_rotary_example} --duration "-1 s"
                STDERR "--duration: the duration must be positive")
bhadyn_cli_test(cli.simulate.bad_duration_unit 2 ARGS simulate ${bhadyn_rotary_example}
                --duration "3 kg" STDERR "--duration: .*time")
bhadyn_cli_test(cli.simulate.sensor_unknown_key 2 ARGS simulate
                ${bhadyn_cli_data}/cli_sim_sensor_unknown_key.json
                STDERR "cli_sim_sensor_unknown_key.json: sensors\\[0\\]\\.channel: unknown key \"channel\"; valid keys: name, distance_from_bit")
bhadyn_cli_test(cli.simulate.sensor_beyond_string 2 ARGS simulate
                ${bhadyn_cli_data}/cli_sim_sensor_beyond_string.json
                STDERR "sensors\\[1\\]\\.distance_from_bit: the sensor is 3657.6 m from the bit, beyond the top of the string \\(3048 m from the bit\\)")
bhadyn_cli_test(cli.simulate.sensor_above_model 2 ARGS simulate
                ${bhadyn_cli_data}/cli_sim_sensor_above_model.json --duration "0.1 s"
                STDERR "sensors\\[1\\]\\.distance_from_bit: sensor \"high\" is 1524 m from the bit, above the top of the model")
# A short run of the bottom 30 m (378 DOFs, about 1 s): after the 0.1 s ramp every sensor turns at
# the operating 80 rpm of the case (the top drive's speed; the torsional transient of the 30 m
# model has decayed to < 0.01 % by 0.4 s: 1 % leaves room for the step), and the near-bit sensor
# carries the torque on bit, 8000 ft.lbf = 10846.6 N.m (no friction in the dynamic model:
# torsional equilibrium; 1 %).
bhadyn_cli_test(cli.simulate.json 0 ARGS simulate ${bhadyn_rotary_example} --model-length "30 m"
                --ramp "0.1 s" --duration "0.4 s" --output-interval "10 ms" --json -
                JSON status = completed samples 41 41 steps 1 100000
                     sensors.near_bit.rpm.last 79.2 80.8 sensors.collar_3.rpm.last 79.2 80.8
                     sensors.near_bit.torque.last 10738 10955 real_time_factor 0 1e6
                     newton_iterations_per_step 0.5 25 factorizations_per_step 0 25)
bhadyn_cli_test(cli.simulate.csv_and_hdf5 0 ARGS simulate ${bhadyn_rotary_example}
                --model-length "30 m" --ramp "0.1 s" --duration "0.1 s" --out ${bhadyn_simulate_out}
                STDOUT "simulate: completed, 0.1 s simulated.*near_bit +displacement_hs +m"
                FILES ${bhadyn_simulate_out}/sensor_near_bit.csv
                      "^time \\[s\\],displacement_hs \\[m\\],displacement_rs \\[m\\],radial_offset \\[m\\],velocity_hs \\[m/s\\],velocity_rs \\[m/s\\],acceleration_hs \\[m/s2\\],acceleration_rs \\[m/s2\\],bending_moment \\[N.m\\],torque \\[N.m\\],axial_force \\[N\\],contact_force \\[N\\],rpm \\[rpm\\]\n0,"
                      ${bhadyn_simulate_out}/simulation.h5 "HDF")
foreach(t cli.simulate.json cli.simulate.csv_and_hdf5 cli.simulate.sensor_above_model
        cli.simulate.bad_duration cli.simulate.bad_duration_unit)
  set_tests_properties(${t} PROPERTIES ENVIRONMENT BHADYN_TOOL_LIBRARY=${PROJECT_SOURCE_DIR}/tool_library)
endforeach()

# Units on the CLI options (issue 16): the same units as the case file; a bare number is in the
# unit the option's --help states (N, N.m, MPa, kN, rpm for the forced options; the case's units
# for buckling --wob and simulate). Bad values name the option and what was expected.
set(bhadyn_example_env BHADYN_TOOL_LIBRARY=${PROJECT_SOURCE_DIR}/tool_library)
bhadyn_cli_test(cli.options.bit_force_not_a_force 2 ARGS forced
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json --bit-force abc
                STDERR "option --bit-force: expected a force such as \"5 klbf\" or \"20 kN\" \\(a bare number is in N\\), got \"abc\""
                ENV ${bhadyn_example_env})
bhadyn_cli_test(cli.options.threshold_wrong_dimension 2 ARGS forced-map
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json --threshold "3 kg"
                STDERR "option --threshold: \"kg\" is a unit of mass, not of moment"
                ENV ${bhadyn_example_env})
bhadyn_cli_test(cli.options.endurance_unknown_unit 2 ARGS forced
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json
                --endurance-limit "30 kpsi" STDERR "option --endurance-limit: unknown unit \"kpsi\".*accepted units: .*ksi"
                ENV ${bhadyn_example_env})
bhadyn_cli_test(cli.options.negative_bit_force 2 ARGS forced
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json --bit-force "-5 kN"
                STDERR "option --bit-force: must not be negative"
                ENV ${bhadyn_example_env})
bhadyn_cli_test(cli.options.sweep_wrong_unit 2 ARGS forced-map
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json --wob "10:40:5 ft"
                STDERR "option --wob: \"ft\" is a unit of length, not of force"
                ENV ${bhadyn_example_env})
bhadyn_cli_test(cli.options.buckling_wob_not_a_force 2 ARGS buckling
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json --wob "30 kN.m"
                STDERR "option --wob: \"kN.m\" is a unit of moment, not of force.*bare number is in klbf"
                ENV ${bhadyn_example_env})
# The values arrive in SI (docs/validation.md "CLI options, input checks and outputs"):
# --threshold "20 kN.m" is 20000 N.m; --wob "10:20:10 klbf" rows are
# 10 and 20 klbf = 44482.216 and 88964.432 N (1 lbf = 4.4482216152605 N; 1e-6 relative);
# --endurance-limit "30 ksi" is 30000 lbf/in2 = 206.84272e6 Pa (1e-6 relative). One rpm point.
bhadyn_cli_test(cli.options.forced_map_units 0 ARGS forced-map
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json --rpm "60:60:1 rpm"
                --wob "10:20:10 klbf" --threshold "20 kN.m" --json -
                JSON moment_threshold_nm 19999.99 20000.01 rows.0.wob_n 44482.17 44482.26
                     rows.1.wob_n 88964.34 88964.52 rpm.0 59.99999 60.00001
                ENV ${bhadyn_example_env})
bhadyn_cli_test(cli.options.forced_units 0 ARGS forced
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json --rpm "1:1:1 Hz"
                --endurance-limit "30 ksi" --bit-force "5 klbf" --no-profiles --json -
                JSON endurance_limit_pa 206842512 206842926 rpm.0 59.99999 60.00001
                ENV ${bhadyn_example_env})
bhadyn_cli_test(cli.options.help_states_bare_units 0 ARGS forced --help
                STDOUT "--bit-force.*a bare number is in N.*--threshold.*a bare number is in N\\.m")

# Help and docs agree both ways (issue 16 item 5): tests/cli/help_docs.cmake.
add_test(NAME cli.help_matches_docs
         COMMAND ${CMAKE_COMMAND} -DBHADYN=$<TARGET_FILE:bhadyn> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DGUI=${BHADYN_BUILD_GUI} -P ${PROJECT_SOURCE_DIR}/tests/cli/help_docs.cmake)
set_tests_properties(cli.help_matches_docs PROPERTIES LABELS cli)

# Exit codes, one table for every command (README.md, docs/file-format.md "Exit codes", the
# `bhadyn --help` footer). 0: cli.check.small_case; 3: cli.critical_speeds.buckled
# (tests/basic); 130: SimulateCli.* (tests/report/simulate_cli_test.cpp). 2 and 1 here:
bhadyn_cli_test(cli.exit.help_lists_the_codes 0 ARGS --help
                STDOUT "Exit codes:.*0 +finished.*1 +an output could not be written.*2 +bad input or usage.*3 +numerical failure.*130 +interrupted")
bhadyn_cli_test(cli.exit.unknown_command 2 ARGS critical-speed ${bhadyn_cli_data}/cli_small_case.json
                STDERR "unknown command 'critical-speed' \\(did you mean 'critical-speeds'\\?\\)")
bhadyn_cli_test(cli.exit.unknown_command_help 2 ARGS no-such-command --help
                STDERR "unknown command 'no-such-command'; 'bhadyn --help' lists the commands")
bhadyn_cli_test(cli.exit.unknown_option 2 ARGS check ${bhadyn_cli_data}/cli_small_case.json --no-such
                OUTPUT "--no-such")
bhadyn_cli_test(cli.exit.bad_tool_library_ref 2 ARGS check
                ${PROJECT_SOURCE_DIR}/examples/motor-6.75in-near-vertical.json
                STDERR "bha\\[0\\]\\.ref: unknown tool-library id \"bit-pdc-8.5in-6b\" \\(the library has 0 entries.*it is read from \\$BHADYN_TOOL_LIBRARY, else from the tool_library folder")
# An output that cannot be written is 1, not the bad-input 2: --csv onto an existing file (the
# survey CSV of these tests is never touched: the folder cannot be created), --json into a folder
# that does not exist.
bhadyn_cli_test(cli.exit.csv_onto_a_file 1 ARGS natfreq ${bhadyn_cli_data}/cli_small_case.json
                --csv ${bhadyn_cli_data}/cli_survey.csv
                STDERR "error: cannot write the output: .*cli_survey.csv: [A-Za-z ]+")
bhadyn_cli_test(cli.exit.json_into_missing_folder 1 ARGS check ${bhadyn_cli_data}/cli_small_case.json
                --json ${CMAKE_CURRENT_BINARY_DIR}/no_such_folder/check.json
                STDERR "error: cannot write the output: .*no_such_folder/check.json: cannot create a temporary file")
