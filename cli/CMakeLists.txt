# The btfx command: main.cpp plus one cmd_<name>.cpp per subcommand. It is the one target that links
# every library; no library links it.
file(GLOB btfx_command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(btfx main.cpp ${btfx_command_sources})
target_link_libraries(btfx PRIVATE btfx_bench btfx_scene btfx_engine btfx_acquire btfx_capture btfx_compress btfx_format btfx_image
                                   btfx_base CLI11::CLI11)
btfx_target_defaults(btfx)
# The command sits at the top of the build tree: ./build/btfx
set_target_properties(btfx PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
