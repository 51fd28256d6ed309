# btfx_add_shaders(TARGET name OUTPUT_DIR dir SOURCES a.vert.glsl b.comp.glsl ...
#                  [VARIANTS a.vert.glsl:a_textured.vert:DEFINE ...])
# Compiles each GLSL file to <OUTPUT_DIR>/<a.vert>.spv with glslangValidator. The stage comes from the
# middle extension (name.stage.glsl). A depfile records every #include, so editing a shared header
# rebuilds the shaders that use it. A variant compiles a source again with one macro defined, under
# another name (a_textured.vert.spv): the same code with or without a feature, where a specialisation
# constant would not do (varyings and bindings, which lavapipe pays for whether used or not).
function(btfx_add_shaders)
  cmake_parse_arguments(ARG "" "TARGET;OUTPUT_DIR" "SOURCES;VARIANTS" ${ARGN})
  set(outputs)
  set(builds)
  foreach(source IN LISTS ARG_SOURCES)
    get_filename_component(name ${source} NAME)
    string(REGEX REPLACE "\\.glsl$" "" base ${name}) # mesh.vert
    list(APPEND builds "${source}:${base}:")
  endforeach()
  list(APPEND builds ${ARG_VARIANTS})
  foreach(build IN LISTS builds)
    string(REPLACE ":" ";" parts "${build}")
    list(LENGTH parts count)
    list(GET parts 0 source)
    list(GET parts 1 base)
    set(defines)
    if(count GREATER 2)
      list(GET parts 2 define)
      if(define)
        set(defines -D${define})
      endif()
    endif()
    string(REGEX REPLACE "^.*\\.([a-z]+)$" "\\1" stage ${base}) # vert
    set(spv ${ARG_OUTPUT_DIR}/${base}.spv)
    set(dep ${ARG_OUTPUT_DIR}/${base}.d)
    add_custom_command(
      OUTPUT ${spv}
      # vulkan1.3 SPIR-V uses LocalSizeId; the device enables maintenance4 for it (see engine/device.cpp).
      COMMAND Vulkan::glslangValidator -V --target-env vulkan1.3 -S ${stage} -g ${defines}
              --depfile ${dep} -o ${spv} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source}
      DEPFILE ${dep}
      COMMENT "GLSL ${base}"
      VERBATIM)
    list(APPEND outputs ${spv})
  endforeach()
  add_custom_target(${ARG_TARGET} ALL DEPENDS ${outputs})
endfunction()
