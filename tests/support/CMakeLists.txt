add_library(btfx_test_support INTERFACE)
target_include_directories(btfx_test_support INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
# doctest's runner and main(), compiled once for every suite (about 30 s a copy under the CI sanitizers).
add_library(btfx_doctest_main STATIC doctest_main.cpp)
target_link_libraries(btfx_doctest_main PUBLIC doctest::doctest)
btfx_target_defaults(btfx_doctest_main)
