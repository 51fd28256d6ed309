# btfx_engine: Vulkan rendering of compressed models, headless on lavapipe or in a GLFW window.
# vk/      Vulkan objects: device, buffers, images, shaders, pipelines, render targets, the window
# render/  what is drawn with them: the frame plan, texture sources and cache, the passes (scenes: scene/)
# vk/ never includes render/ (tests/layering checks it).
add_library(btfx_engine STATIC
  vk/vk_check.cpp
  vk/device.cpp
  vk/buffer.cpp
  vk/texel_buffer.cpp
  vk/image.cpp
  vk/texture.cpp
  vk/shader.cpp
  vk/pipeline.cpp
  vk/render_target.cpp
  vk/frame_context.cpp
  vk/gpu_timer.cpp
  vk/window.cpp
  vk/window_input.cpp
  render/mesh.cpp
  render/mesh_lod.cpp
  render/sampling.cpp
  render/rotation_fit.cpp
  render/texture_cache.cpp
  render/visibility.cpp
  render/frame_plan.cpp
  render/decode_prefetch.cpp
  render/btf_model_pass.cpp
  render/btf_view.cpp
  render/deformation.cpp
  render/camera.cpp
  render/lit_mesh_pass.cpp
  render/pbr_mesh_pass.cpp
  render/shadow_map.cpp
  render/decode_pass.cpp
  render/gpu_model.cpp
  render/model_decode_pass.cpp
  render/texture_source.cpp
  render/database_source.cpp
)
target_include_directories(btfx_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_engine PUBLIC btfx_format btfx_image btfx_base btfx_shader_layout Vulkan::Vulkan
                                  PRIVATE Eigen3::Eigen glfw)
btfx_target_defaults(btfx_engine)
