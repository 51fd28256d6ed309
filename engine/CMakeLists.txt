# btfx_engine: Vulkan rendering of compressed models, headless on lavapipe or in a GLFW window.
add_library(btfx_engine STATIC
  vk_check.cpp
  device.cpp
)
target_include_directories(btfx_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_engine PUBLIC btfx_compress btfx_shader_layout Vulkan::Vulkan)
btfx_target_defaults(btfx_engine)
