# btfx_bench: benchmarks and the demo, apart from the libraries they measure:
#   table2_bench.h   the paper's Table 2 (compression) on the synthetic BTF (synthetic_btf.h) or a raw database
#   render_bench.h   milliseconds per frame of a compressed model on the engine's two render paths
#   load_bench.h     what a user waits for before the first frame of a model or raw database, and its memory
#   orbit.h          the benchmarks' camera around a model
#   scene_bench.h    milliseconds per frame of a composed scene, per pass
#   fidelity.h       renders against a synthetic capture's ground truth, captured and off the lattice
#   held_back.h      a capture with some slots held back from acquisition (interpolation, not memorisation)
#   report.h         `btfx bench report`: speed against error end to end (report_format.cpp: its tables;
#                    report_plots.h: its gnuplot plots; equal_psnr.h: sizes at equal image error)
#   demo.h           the whole pipeline on the built-in post box, each stage timed against its error
# The btfx command's `bench` and `demo` subcommands only parse options and call these.
add_library(btfx_bench STATIC
  synthetic_btf.cpp
  percentile.cpp
  table2_bench.cpp
  orbit.cpp
  render_bench.cpp
  load_bench.cpp
  scene_bench.cpp
  demo.cpp
  fidelity.cpp
  held_back.cpp
  report.cpp
  report_format.cpp
  report_plots.cpp
  equal_psnr.cpp
)
target_include_directories(btfx_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_bench PUBLIC btfx_scene btfx_engine btfx_compress btfx_format btfx_base
                                 PRIVATE btfx_acquire btfx_capture btfx_image)
btfx_target_defaults(btfx_bench)
