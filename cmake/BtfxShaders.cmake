# btfx_add_shaders(TARGET name OUTPUT_DIR dir SOURCES a.vert.glsl b.comp.glsl ...)
# Compiles each GLSL file to <OUTPUT_DIR>/<a.vert>.spv with glslangValidator. The stage comes from the
# middle extension (name.stage.glsl). A depfile records every #include, so editing a shared header
# rebuilds the shaders that use it.
function(btfx_add_shaders)
  cmake_parse_arguments(ARG "" "TARGET;OUTPUT_DIR" "SOURCES" ${ARGN})
  set(outputs)
  foreach(source IN LISTS ARG_SOURCES)
    get_filename_component(name ${source} NAME)
    string(REGEX REPLACE "\\.glsl$" "" base ${name})           # mesh.vert
    string(REGEX REPLACE "^.*\\.([a-z]+)$" "\\1" stage ${base}) # vert
    set(spv ${ARG_OUTPUT_DIR}/${base}.spv)
    set(dep ${ARG_OUTPUT_DIR}/${base}.d)
    add_custom_command(
      OUTPUT ${spv}
      # vulkan1.3 SPIR-V uses LocalSizeId; the device enables maintenance4 for it (see engine/device.cpp).
      COMMAND Vulkan::glslangValidator -V --target-env vulkan1.3 -S ${stage} -g
              --depfile ${dep} -o ${spv} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
      MAIN_DEPENDENCY ${CMAKE_CURRENT_SOURCE_DIR}/${source}
      DEPFILE ${dep}
      COMMENT "GLSL ${source}"
      VERBATIM)
    list(APPEND outputs ${spv})
  endforeach()
  add_custom_target(${ARG_TARGET} ALL DEPENDS ${outputs})
endfunction()
