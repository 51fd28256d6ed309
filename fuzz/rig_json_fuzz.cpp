// rig.json of a capture set (capture/format/rig_json.h): the input as the file, read and validated.
#include "capture/format/rig_json.h"
#include "fuzz/fuzz_target.h"

BTFX_FUZZ_TARGET(rig_json)(const uint8_t* data, size_t size) {
  try {
    const std::filesystem::path path = btfx::fuzz::writeScratch("rig.json", std::span(data, size));
    const btfx::Result<btfx::capture::Rig> rig = btfx::capture::readRigFile(path);
    if (rig) (void)btfx::capture::validateRigLattice(rig.value(), path.string());
  } catch (const btfx::Failure&) {
  }
  return 0;
}
