# btfx_engine: Vulkan rendering of compressed models, headless on lavapipe or in a GLFW window.
add_library(btfx_engine STATIC
  vk_check.cpp
  device.cpp
  buffer.cpp
  texel_buffer.cpp
  image.cpp
  shader.cpp
  pipeline.cpp
  render_target.cpp
  image_data.cpp
  image_diff.cpp
  mesh.cpp
  sampling.cpp
  rotation_fit.cpp
  frame_plan.cpp
  btf_model_pass.cpp
  deformation.cpp
  scene.cpp
  camera.cpp
  lit_mesh_pass.cpp
  decode_pass.cpp
  gpu_model.cpp
  model_decode_pass.cpp
  texture_source.cpp
  database_source.cpp
  window.cpp
)
target_include_directories(btfx_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_engine PUBLIC btfx_compress btfx_shader_layout Vulkan::Vulkan
                                  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs OpenEXR::OpenEXR glfw)
btfx_target_defaults(btfx_engine)

add_subdirectory(cli)
