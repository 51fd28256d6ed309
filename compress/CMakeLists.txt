# btfx_compress: pure CPU numerics (Eigen; no Vulkan, no OpenCV), paper section 4: from the raw BTF
# database to the compressed model, both defined in format/.
add_library(btfx_compress STATIC
  tensor.cpp
  expansion.cpp
  stopping_rule.cpp
  power_method.cpp
  fused_contraction.cpp
  subspace.cpp
  svd_baseline.cpp
  symmetric_eigen.cpp
  quantize.cpp
  factored_dc.cpp
  packing.cpp
  colour_space.cpp
  channel_compressor.cpp
  missing.cpp
  tucker.cpp
  colour_mode.cpp
  polygon_compressor.cpp
  refine.cpp
)
target_include_directories(btfx_compress PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_compress PUBLIC btfx_format btfx_base Eigen3::Eigen Threads::Threads)
btfx_target_defaults(btfx_compress)
