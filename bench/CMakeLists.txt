# btfx_bench: benchmarks and the demo's measured stages, apart from the libraries they measure: the
# paper's Table 2 (table2_bench.h) on the synthetic BTF (synthetic_btf.h) or a raw database.
add_library(btfx_bench STATIC
  synthetic_btf.cpp
  table2_bench.cpp
)
target_include_directories(btfx_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_bench PUBLIC btfx_compress btfx_format btfx_base)
btfx_target_defaults(btfx_bench)
