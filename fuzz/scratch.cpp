// The per-process scratch folder of fuzz/fuzz_target.h.
#include <fstream>
#include <system_error>

#include <unistd.h>

#include "base/error.h"
#include "fuzz/fuzz_target.h"

namespace btfx::fuzz {
namespace {

struct ScratchDir {
  std::filesystem::path path;
  ScratchDir() {
    path = std::filesystem::temp_directory_path() / ("btfx-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec); // a crash leaves it behind; nothing else does
  }
};

} // namespace

const std::filesystem::path& scratchDir() {
  static const ScratchDir dir;
  return dir.path;
}

std::filesystem::path writeScratch(const std::string& name, std::span<const uint8_t> bytes) {
  const std::filesystem::path path = scratchDir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  out.close();
  if (!out) throw Failure(runtimeError("fuzz: cannot write " + path.string()));
  return path;
}

} // namespace btfx::fuzz
