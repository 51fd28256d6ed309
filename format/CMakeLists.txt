# btfx_format: the files the stages hand each other (FORMATS.md): the raw BTF database (btf_database.h),
# the compressed model (model_format.h) with its grid, packings and 16-bit numbers (grid.h, quantized.h,
# tucker_terms.h, colour_terms.h), the mesh both carry (mesh.h), the triangular texel lattice (texel_lattice.h), and the
# byte I/O and checksum under them. No numerics beyond reading and writing: the engine links this, not
# compress/.
add_library(btfx_format STATIC
  grid.cpp
  quantized.cpp
  mesh.cpp
  crc32.cpp
  texel_lattice.cpp
  btf_database.cpp
  model_format.cpp
  model_file.cpp
  tucker_terms.cpp
  colour_terms.cpp
)
target_include_directories(btfx_format PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_format PUBLIC btfx_base PRIVATE ZLIB::ZLIB zstd::libzstd_shared)
btfx_target_defaults(btfx_format)
