# libFuzzer targets for every parser of outside input (docs/reliability.md). A separate CMake
# configuration, built with clang 14 and only when BHADYN_FUZZ=ON; tools/fuzz.sh configures it:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#         -DBHADYN_FUZZ=ON -DBHADYN_BUILD_TESTS=OFF -DBHADYN_BUILD_GUI=OFF
# The parsers (layers model, io and witsml, and the GUI script parser) get coverage instrumentation and
# ASan + UBSan; each target links libFuzzer's main. The properties checked are in fuzz_checks.hpp.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BHADYN_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(bhadyn_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
foreach(layer IN ITEMS model io witsml)
  target_compile_options(bhadyn_${layer} PRIVATE -fsanitize=fuzzer-no-link ${bhadyn_fuzz_sanitizers})
endforeach()

# One target per parser.
set(BHADYN_FUZZ_TARGETS case_file quantity survey_csv time_series_csv tool_library gui_script witsml
    study_file)
foreach(name IN LISTS BHADYN_FUZZ_TARGETS)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE bhadyn::io)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${bhadyn_fuzz_sanitizers})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(fuzz_${name} PRIVATE BHADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  bhadyn_warnings(fuzz_${name})
endforeach()
# The GUI script parser is one source of the gui layer that needs only the model layer (no GL, no
# ImGui), so the fuzzer compiles it in directly (instrumented) and the GUI build stays off here.
target_link_libraries(fuzz_witsml PRIVATE bhadyn::witsml)
target_sources(fuzz_gui_script PRIVATE ${PROJECT_SOURCE_DIR}/src/gui/script_parse.cpp)
list(TRANSFORM BHADYN_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE bhadyn_fuzz_executables)
add_custom_target(fuzzers DEPENDS ${bhadyn_fuzz_executables})
