# The one CLI test helper (included by tests/CMakeLists.txt before every tests.cmake):
#   bhadyn_cli_test(NAME RC ARGS <args...> [STDOUT regex] [STDERR regex] [OUTPUT regex]
#                   [JSON <path> <lo> <hi> | <path> = <text> ...] [FILES <file> <regex> ...]
#                   [LABELS l1;l2] [ENV VAR=value] [EXE program])
# runs `bhadyn <args>` through expect_run.cmake, which checks the exit code RC and the output
# together (CTest's PASS_REGULAR_EXPRESSION ignores the exit code) and prints expected vs actual.
# JSON checks read stdout (pass `--json -` in ARGS); a numeric check is a closed range [lo, hi],
# with the reference and its tolerance in a comment next to the call. FILES: files the command
# writes (removed before the run) and a regex each must match. Default label: cli; default
# tool library: an empty folder (tests/data/no_library).
set(bhadyn_cli_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(bhadyn_cli_driver ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_run.cmake)

function(bhadyn_cli_test name rc)
  cmake_parse_arguments(ARG "" "STDOUT;STDERR;OUTPUT;ENV;EXE" "ARGS;JSON;FILES;LABELS" ${ARGN})
  if(NOT ARG_EXE)
    set(ARG_EXE $<TARGET_FILE:bhadyn>)
  endif()
  list(JOIN ARG_ARGS "|" args)
  set(defs -DCOMMAND=${ARG_EXE}|${args} -DEXPECT_RC=${rc})
  foreach(stream STDOUT STDERR OUTPUT)
    if(ARG_${stream})
      list(APPEND defs "-D${stream}_REGEX=${ARG_${stream}}")
    endif()
  endforeach()
  if(ARG_JSON)
    list(JOIN ARG_JSON "|" checks)
    list(APPEND defs "-DJSON_CHECKS=${checks}")
  endif()
  if(ARG_FILES)
    list(JOIN ARG_FILES "|" files)
    list(APPEND defs "-DFILE_CHECKS=${files}")
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS cli)
  endif()
  if(NOT ARG_ENV)
    set(ARG_ENV BHADYN_TOOL_LIBRARY=${bhadyn_cli_data}/no_library)
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${bhadyn_cli_driver})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "${ARG_ENV}")
endfunction()
