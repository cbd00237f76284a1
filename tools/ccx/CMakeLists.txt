# CalculiX cross-checks (tools/ccx/README.md). Not part of the product: a small tool and CTest
# tests that run `ccx` when it is installed (exit 77 = skipped otherwise).
add_executable(bhadyn_ccx_compare ccx_compare.cpp ccx_chain.cpp ccx_deck.cpp ccx_run.cpp)
target_link_libraries(bhadyn_ccx_compare PRIVATE bhadyn::pro bhadyn::basic bhadyn::io)
bhadyn_warnings(bhadyn_ccx_compare)
if(BHADYN_BUILD_TESTS)
  # Runs the tool, passes only when it exits 0 AND prints every expected line (check.sh).
  function(bhadyn_ccx_test name)
    cmake_parse_arguments(T "" "" "ARGS;EXPECT" ${ARGN})
    add_test(NAME ccx.cross_check.${name}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check.sh ${T_EXPECT} --
                     $<TARGET_FILE:bhadyn_ccx_compare> ${T_ARGS}
                     --workdir ${CMAKE_CURRENT_BINARY_DIR}/${name})
    set_tests_properties(ccx.cross_check.${name} PROPERTIES LABELS validation SKIP_RETURN_CODE 77)
  endfunction()
  # Tolerances: about 1.5x the worst error achieved (docs/validation.md, "CalculiX cross-checks").
  # Straight-hole model, 124 m packed BHA at 20 deg, 15 klbf: 40 CalculiX modes = 38 lateral
  # (0.047 %), 1 torsional (0.013 %), 1 axial (0.003 %).
  bhadyn_ccx_test(rotary_bha
    ARGS ${PROJECT_SOURCE_DIR}/tests/basic/data/rotary_bha_120m.json --modes 40 --show-modes
         --tolerance-lateral 0.0007 --tolerance-torsional 0.0002 --tolerance-axial 0.0001
    EXPECT "^mode kinds: 40 CalculiX modes, 0 mixed" "^lateral: 38 modes, worst .* PASS$" "^torsional: 1 modes, worst .* PASS$"
           "^axial: 1 modes, worst .* PASS$")
  # Straight-hole model of the rotary pendulum example (vertical, 30 klbf): 30 CalculiX modes =
  # 28 lateral (0.089 %), the torsional 12.10 Hz mode (0.028 %), the axial 19.77 Hz (0.001 %).
  bhadyn_ccx_test(rotary_example
    ARGS ${PROJECT_SOURCE_DIR}/examples/rotary-pendulum-12in.json --modes 30 --show-modes
         --tolerance-lateral 0.0013 --tolerance-torsional 0.0004 --tolerance-axial 0.0001
    EXPECT "^mode kinds: 30 CalculiX modes, 0 mixed" "^lateral: 28 modes, worst .* PASS$" "^torsional: 1 modes, worst .* PASS$"
           "^axial: 1 modes, worst .* PASS$" "torsional +1 +12\\.10[0-9]+ +12\\.09[0-9]+")
  # Straight-hole model of the 3D-chain case (same pins): 18 lateral (0.156 %), torsional
  # (0.049 %), axial (0.002 %); the 3D chain with the raised penalty is within 0.012 % of it.
  bhadyn_ccx_test(straight_hole_inclined
    ARGS ${CMAKE_CURRENT_SOURCE_DIR}/cases/inclined_bha_30deg.json --modes 20 --show-modes
         --tolerance-lateral 0.0025 --tolerance-torsional 0.0007 --tolerance-axial 0.0001
    EXPECT "^mode kinds: 20 CalculiX modes, 0 mixed" "^lateral: 18 modes, worst .* PASS$"
           "^torsional: 1 modes, worst .* PASS$" "^axial: 1 modes, worst .* PASS$")
  # 3D chain (pro statics + modal about the static state), 30 deg straight hole, pinned bit and
  # three stabilizers at gauge, penalty raised to 1e11 N/m: deflection 0.054 %, moment 0.128 %
  # (of the largest), 18 lateral (0.168 %), 1 torsional (0.049 %), 1 axial (0.002 %).
  bhadyn_ccx_test(chain3d_inclined
    ARGS ${CMAKE_CURRENT_SOURCE_DIR}/cases/inclined_bha_30deg.json --chain3d --modes 20
         --contact-stiffness 1e11 --show-modes --static-tolerance 0.002
         --tolerance-lateral 0.0025 --tolerance-torsional 0.0007 --tolerance-axial 0.0001
    EXPECT "^mode kinds: 20 CalculiX modes, 0 mixed" "^statics: deflection worst .* PASS$" "^lateral: 18 modes, worst .* PASS$"
           "^torsional: 1 modes, worst .* PASS$" "^axial: 1 modes, worst .* PASS$")
endif()
