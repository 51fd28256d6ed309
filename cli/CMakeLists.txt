# The btfx command: main.cpp plus one cmd_<name>.cpp per subcommand. It is the one target that links
# every library; no library links it.
file(GLOB btfx_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(btfx main.cpp ${btfx_command_sources})
target_link_libraries(btfx PRIVATE btfx_bench btfx_scene btfx_engine btfx_acquire btfx_capture btfx_cluster btfx_compress btfx_format btfx_image
                                   btfx_base CLI11::CLI11)
btfx_target_defaults(btfx)
# CLI11 2.1 is header-only and compiles its validators and helpers into every file that includes it
# (about 30 s a file under the CI build's sanitizers, more than most commands' own code): the command's
# files compile as two unity files, one a core.
set_target_properties(btfx PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
# The command sits at the top of the build tree: ./build/btfx
set_target_properties(btfx PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
