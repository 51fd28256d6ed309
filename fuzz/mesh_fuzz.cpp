// Meshes through OpenMesh (acquire/mesh_io.h). OpenMesh picks its reader by the file's extension, so the
// first byte picks it (kExtensions[byte % 4]) and the rest is the file.
#include "acquire/mesh_io.h"
#include "fuzz/fuzz_target.h"

namespace {
constexpr const char* kExtensions[] = {"ply", "obj", "off", "stl"};
}

BTFX_FUZZ_TARGET(mesh)(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  try {
    const std::string name = std::string("fuzz.") + kExtensions[data[0] % 4];
    const std::filesystem::path path = btfx::fuzz::writeScratch(name, std::span(data + 1, size - 1));
    (void)btfx::acquire::readMesh(path);
  } catch (const btfx::Failure&) {
  }
  return 0;
}
