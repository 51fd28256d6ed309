add_library(btfx_test_support INTERFACE)
target_include_directories(btfx_test_support INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
