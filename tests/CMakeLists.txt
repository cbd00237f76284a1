# Tests mirror the layers: tests/<layer>/*_test.cpp (label unit), *_validation.cpp (label
# validation: physics against closed forms and reference numbers) and *_slow.cpp (label slow,
# skipped by the sanitizer run). Each group is one GoogleTest executable per layer.
# A folder may add command-line and example tests in its own tests.cmake.
include(GoogleTest)

function(bhadyn_add_test_group layer kind label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_${kind}.cpp)
  if(NOT sources)
    return()
  endif()
  set(target test_${layer}_${kind})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE bhadyn::${layer} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE BHADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             BHADYN_BINARY="$<TARGET_FILE:bhadyn>")
  bhadyn_warnings(${target})
  gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 120)
endfunction()

set(BHADYN_TEST_LAYERS model signal io witsml analytic fem basic pro td study report scene)
if(BHADYN_BUILD_GUI)
  list(APPEND BHADYN_TEST_LAYERS render publish gui)
endif()
foreach(layer IN LISTS BHADYN_TEST_LAYERS)
  bhadyn_add_test_group(${layer} test unit)
  bhadyn_add_test_group(${layer} validation validation)
  bhadyn_add_test_group(${layer} slow slow)
endforeach()

include(${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.cmake)  # bhadyn_cli_test: exit code + output
file(GLOB parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
foreach(part IN LISTS parts)
  if(NOT BHADYN_BUILD_GUI AND part MATCHES "/gui/tests.cmake$")
    continue()  # needs the render and gui targets
  endif()
  include(${part})
endforeach()
