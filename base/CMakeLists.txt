# btfx_base: what every btfx library shares and nothing else: errors and exit codes (error.h), outputs
# written to a temporary and renamed, interrupts and kills included (temporary.h, atomic_file.h), JSON reading whose errors name file and field
# (json.h), the terminal progress bar (progress.h), the one thread pool (parallel.h), the thread CPU clock.
add_library(btfx_base STATIC
  error.cpp
  temporary.cpp
  atomic_file.cpp
  progress.cpp
  json.cpp
  parallel.cpp
)
target_include_directories(btfx_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(btfx_base PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
btfx_target_defaults(btfx_base)
