# Test suites mirror the libraries (tests/base, tests/image, tests/format, tests/compress, tests/capture,
# tests/acquire, tests/engine), each one doctest
# executable registered with CTest test by test. GPU tests carry the CTest label "gpu".
include(doctest)

# btfx_add_test_suite(name LABELS l... SOURCES s... LIBS lib... [ENVIRONMENT VAR=value...])
function(btfx_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "LABELS;SOURCES;LIBS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE btfx_doctest_main btfx_test_support ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE BTFX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             BTFX_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  btfx_target_defaults(${name})
  set(properties LABELS "${ARG_LABELS}" TIMEOUT 600)
  if(ARG_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT "${ARG_ENVIRONMENT}")
  endif()
  doctest_discover_tests(${name} PROPERTIES ${properties})
endfunction()

add_subdirectory(support)
add_subdirectory(base)
add_subdirectory(image)
add_subdirectory(format)
add_subdirectory(compress)
add_subdirectory(capture)
add_subdirectory(acquire)
add_subdirectory(engine)
add_subdirectory(scene)
add_subdirectory(bench)
add_subdirectory(cli)

# The layering of the README's diagram: a library includes only the libraries below it.
add_test(NAME layering.includes COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/tests/layering/check_includes.cmake)
set_tests_properties(layering.includes PROPERTIES LABELS cpu)
