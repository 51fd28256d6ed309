# btfx_target_defaults(target): the project's warning set, warnings as errors in CI builds, sanitizers.
add_library(btfx_options INTERFACE)
target_compile_options(btfx_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                              -Wcast-align -Wnull-dereference -Wimplicit-fallthrough
                                              -Wno-missing-field-initializers) # Vulkan structs are built as T{sType}
if(BTFX_WERROR)
  # GCC 12 reports -Wnull-dereference false positives inside libstdc++ and CLI11 headers at -O2 without
  # sanitizers (Release, RelWithDebInfo): kept as warnings there, errors elsewhere.
  target_compile_options(btfx_options INTERFACE -Werror $<$<NOT:$<BOOL:${BTFX_SANITIZE}>>:-Wno-error=null-dereference>)
endif()
if(BTFX_SANITIZE)
  # -fno-sanitize-recover makes any UBSan finding fail the test that hit it.
  target_compile_options(btfx_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                -fno-omit-frame-pointer)
  target_link_options(btfx_options INTERFACE -fsanitize=address,undefined)
endif()

if(BTFX_CI)
  # Line tables only (after RelWithDebInfo's -g): the sanitizers' stack traces keep their files and lines,
  # and the template-heavy files (CLI11, Eigen) build about a quarter faster.
  target_compile_options(btfx_options INTERFACE -g1)
endif()

function(btfx_target_defaults target)
  target_link_libraries(${target} PRIVATE btfx_options)
endfunction()
