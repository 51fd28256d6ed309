# GLSL only. Each shader becomes build/spirv/<name>.<stage>.spv; engine code finds the folder through
# the BTFX_SPIRV_DIR compile definition of btfx_spirv_dir.
set(BTFX_SPIRV_DIR ${CMAKE_BINARY_DIR}/spirv CACHE INTERNAL "")
file(MAKE_DIRECTORY ${BTFX_SPIRV_DIR})
btfx_add_shaders(TARGET btfx_spirv OUTPUT_DIR ${BTFX_SPIRV_DIR} SOURCES
  lit_mesh.vert.glsl
  lit_mesh.frag.glsl
  pbr_mesh.vert.glsl
  pbr_mesh.frag.glsl
  shadow.frag.glsl
  shadow_mesh.vert.glsl
  shadow_btf.vert.glsl
  decode_terms.comp.glsl
  decode_model.comp.glsl
  decode.vert.glsl
  decode.frag.glsl
  factored_coefficients.comp.glsl
  factored.vert.glsl
  factored.frag.glsl
  VARIANTS
  pbr_mesh.vert.glsl:pbr_mesh_textured.vert:BTFX_TEXTURED
  pbr_mesh.frag.glsl:pbr_mesh_textured.frag:BTFX_TEXTURED
)

# The layout header shared by GLSL and C++ (shaders/layout.h).
add_library(btfx_shader_layout INTERFACE)
target_include_directories(btfx_shader_layout INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(btfx_shader_layout INTERFACE BTFX_SPIRV_DIR="${BTFX_SPIRV_DIR}")
target_link_libraries(btfx_shader_layout INTERFACE glm::glm)
add_dependencies(btfx_shader_layout btfx_spirv)
