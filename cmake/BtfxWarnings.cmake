# btfx_target_defaults(target): the project's warning set, warnings as errors in CI builds, sanitizers.
add_library(btfx_options INTERFACE)
target_compile_options(btfx_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                              -Wcast-align -Wnull-dereference -Wimplicit-fallthrough
                                              -Wno-missing-field-initializers) # Vulkan structs are built as T{sType}
if(BTFX_WERROR)
  target_compile_options(btfx_options INTERFACE -Werror)
endif()
if(BTFX_SANITIZE)
  # -fno-sanitize-recover makes any UBSan finding fail the test that hit it.
  target_compile_options(btfx_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                -fno-omit-frame-pointer)
  target_link_options(btfx_options INTERFACE -fsanitize=address,undefined)
endif()

function(btfx_target_defaults target)
  target_link_libraries(${target} PRIVATE btfx_options)
endfunction()
