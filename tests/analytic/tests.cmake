# CLI tests of the analytical commands (label cli): natfreq, buckling and snaking run end to end on
# small case files in tests/data/analytic/. Each checks the exit code and the output together
# (bhadyn_cli_test, tests/cli/cli_test.cmake) and pins the numbers of docs/validation.md (reference
# sections R1, R3, R4) as closed ranges: the printed precision of the reference, unless stated.
set(analytic_data ${CMAKE_CURRENT_SOURCE_DIR}/data/analytic)

# Two-section string in air (R1.3): axial f1 = 0.2843 Hz, torsional f1 = 0.1491 Hz (4 figures).
bhadyn_cli_test(cli_analytic_natfreq_json 0
  ARGS natfreq ${analytic_data}/two_section_air.json --json -
  JSON status = ok damping = undamped
       axial.0.frequency_hz 0.28425 0.28435 torsional.0.frequency_hz 0.14905 0.14915)
bhadyn_cli_test(cli_analytic_natfreq_text 0
  ARGS natfreq ${analytic_data}/two_section_air.json --units si
  STDOUT "Axial natural frequencies \\(undamped\\).*0\\.2843.*Torsional natural frequencies.*0\\.1491.*Critical rotary speeds.*Status: ok")
bhadyn_cli_test(cli_analytic_natfreq_bad_input 2
  ARGS natfreq ${analytic_data}/bit_spring_missing_stiffness.json
  STDERR "error: analysis\\.natfreq\\.bit_axial_stiffness")
# 5 in DP in a horizontal 8.5 in hole (R3.2): F_p = 156.7 kN, Chen helical 221.6 kN; at a WOB of
# 200 kN the pipe is sinusoidally buckled, at 250 kN helically.
bhadyn_cli_test(cli_analytic_buckling_json 0
  ARGS buckling ${analytic_data}/horizontal_dp_mud.json --json -
  JSON status = ok sections.0.state = sinusoidal sections.0.axial_force_n 199999 200001
       sections.0.sinusoidal_load_n 156650 156750 sections.0.helical_load_n 221550 221650)
bhadyn_cli_test(cli_analytic_buckling_wob_option 0
  ARGS buckling ${analytic_data}/horizontal_dp_mud.json --wob "250 kN" --json -
  JSON sections.0.state = helical sections.0.axial_force_n 249999 250001)
# Heisig-Neubert (R4), confined added mass: 81.17 rpm at 0, 62.50 rpm at 100 kN.
bhadyn_cli_test(cli_analytic_snaking_json 0
  ARGS snaking ${analytic_data}/horizontal_dp_mud.json --json -
  JSON status = ok sections.0.points.0.wob_n 0 0 sections.0.points.0.threshold_rpm 81.165 81.175
       sections.0.points.2.wob_n 99999 100001 sections.0.points.2.threshold_rpm 62.495 62.505)
bhadyn_cli_test(cli_analytic_snaking_mass_option 0
  ARGS snaking ${analytic_data}/horizontal_dp_mud.json --mass pipe_and_internal_mud --json -
  JSON mass_model = pipe_and_internal_mud sections.0.points.0.threshold_rpm 109.65 109.75)
# buckling --fe: the FE linearised buckling of the straight-hole model with the q/r foundation
# against Dawson-Paslay 2 sqrt(EI q / r) = 156.72 kN with the case's section (R3.1), 0.1 % as
# StraightHole.LongPipeBucklingMatchesPaslayBogy (achieved 0.02 %; docs/validation.md).
bhadyn_cli_test(cli_analytic_buckling_fe_dawson_paslay 0
  ARGS buckling ${CMAKE_SOURCE_DIR}/tests/data/basic/horizontal_dp_foundation.json --fe --json -
  JSON fe.status = ok fe.critical_wob_n 156565 156877)
