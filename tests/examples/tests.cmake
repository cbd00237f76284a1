# Every shipped example must load and validate against the shipped tool library: one
# `bhadyn check` per examples/*.json (the check also loads every tool_library/*.json file, so a bad
# library entry fails all of them). Exit code 0 and the verdict are checked together.
file(GLOB bhadyn_example_cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.json)
list(FILTER bhadyn_example_cases EXCLUDE REGEX "-study\\.json$")  # study files: bhadyn sweep
foreach(case IN LISTS bhadyn_example_cases)
  get_filename_component(case_name ${case} NAME_WE)
  bhadyn_cli_test(example_check_${case_name} 0 ARGS check ${case}
                  STDOUT "OK: the case is valid" LABELS "unit;example"
                  ENV "BHADYN_TOOL_LIBRARY=${PROJECT_SOURCE_DIR}/tool_library")
endforeach()
