# btfx_compress: pure CPU numerics (no Vulkan, no OpenCV) and the compressed-model format.
# It is the bottom of the stack, so it also holds base/: the error type, atomic file writing,
# the progress bar and checked JSON reading that the other libraries share.
add_library(btfx_compress STATIC
  base/error.cpp
  base/atomic_file.cpp
  base/progress.cpp
  base/json.cpp
  tensor.cpp
  expansion.cpp
  stopping_rule.cpp
  power_method.cpp
  subspace.cpp
  svd_baseline.cpp
  quantize.cpp
  packing.cpp
  colour_space.cpp
  channel_compressor.cpp
  missing.cpp
  tucker.cpp
  synthetic_btf.cpp
  crc32.cpp
  mesh.cpp
  btf_database.cpp
  model_format.cpp
  parallel.cpp
  polygon_compressor.cpp
  table2_bench.cpp
  refine.cpp
)
target_include_directories(btfx_compress PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_compress PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
btfx_target_defaults(btfx_compress)
