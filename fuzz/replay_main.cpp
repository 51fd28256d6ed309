// btfx_fuzz_replay TARGET PATH...: runs every file under each PATH (a folder, read recursively, or a
// file; a missing folder is skipped) through the fuzz target TARGET, as CI does with fuzz/corpus/TARGET
// and fuzz/regressions/TARGET. Exits 1 naming the input if the target lets an exception escape; a crash
// or sanitizer report ends the process as it would in the fuzzer.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "fuzz/fuzz_target.h"

namespace btfx::fuzz {
namespace {

std::map<std::string, TargetFunction>& targets() {
  static std::map<std::string, TargetFunction> all;
  return all;
}

std::vector<uint8_t> readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

} // namespace

bool registerTarget(const char* name, TargetFunction function) {
  targets()[name] = function;
  return true;
}

} // namespace btfx::fuzz

int main(int argc, char** argv) {
  using namespace btfx::fuzz;
  namespace fs = std::filesystem;
  if (argc < 2 || !targets().count(argv[1])) {
    std::fprintf(stderr, "usage: btfx_fuzz_replay TARGET PATH...; targets:");
    for (const auto& [name, function] : targets()) std::fprintf(stderr, " %s", name.c_str());
    std::fprintf(stderr, "\n");
    return 2;
  }
  const TargetFunction target = targets()[argv[1]];
  std::vector<fs::path> inputs;
  for (int i = 2; i < argc; ++i) {
    const fs::path path = argv[i];
    if (fs::is_regular_file(path)) inputs.push_back(path);
    if (!fs::is_directory(path)) continue;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(path))
      if (e.is_regular_file() && e.path().filename() != "README.md") inputs.push_back(e.path());
  }
  std::sort(inputs.begin(), inputs.end());
  for (const fs::path& input : inputs) {
    const std::vector<uint8_t> bytes = readBytes(input);
    try {
      target(bytes.data(), bytes.size());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s escaped the target: %s\n", input.c_str(), argv[1], e.what());
      return 1;
    } catch (...) {
      std::fprintf(stderr, "%s: %s: a non-std exception escaped the target\n", input.c_str(), argv[1]);
      return 1;
    }
  }
  std::printf("%s: %zu inputs replayed\n", argv[1], inputs.size());
  return 0;
}
