#pragma once
// The readers' fuzz targets (fuzz/README.md): one file per reader, each defining its entry point with
// BTFX_FUZZ_TARGET(name)(const uint8_t* data, size_t size). In a libFuzzer build (BTFX_FUZZ) that is
// LLVMFuzzerTestOneInput; in the replay build (btfx_fuzz_replay, CI) it is a function registered under
// `name`, so one executable replays every target's corpus.
//
// Contract of a target: bad input is expected to end in a btfx::Failure or an error Result, which the
// target catches; anything else (a crash, a sanitizer report, a hang, any other exception) is a bug and
// must escape.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace btfx::fuzz {

using TargetFunction = int (*)(const uint8_t* data, size_t size);

// Replay build only: registers a target under name (static initialisation); returns true.
bool registerTarget(const char* name, TargetFunction function);

// A folder of this process's own under the temporary directory (created on first use, removed at exit),
// for readers that take a path: btfx-fuzz-<pid>.
const std::filesystem::path& scratchDir();

// Writes bytes to scratchDir()/name (replacing it) and returns the path; Failure(Runtime) if it cannot.
std::filesystem::path writeScratch(const std::string& name, std::span<const uint8_t> bytes);

} // namespace btfx::fuzz

#ifdef BTFX_FUZZ_REPLAY
#define BTFX_FUZZ_TARGET(name)                                                                              \
  static int btfxFuzz_##name(const uint8_t* data, size_t size);                                            \
  [[maybe_unused]] static const bool btfxFuzzRegistered_##name =                                           \
      ::btfx::fuzz::registerTarget(#name, btfxFuzz_##name);                                                \
  static int btfxFuzz_##name
#else
#define BTFX_FUZZ_TARGET(name) extern "C" int LLVMFuzzerTestOneInput
#endif
