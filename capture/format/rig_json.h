#pragma once
// rig.json of a btfx-capture set: writing, and reading with every field checked (capture/FORMAT.md).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "capture/format/rig.h"
#include "base/error.h"

namespace btfx::capture {

inline constexpr const char* kCaptureFormatName = "btfx-capture";
inline constexpr int kCaptureFormatVersion = 1;
// Indices are written with two digits in image names.
inline constexpr int kMaxIndexCount = 100;
// Calibrated rigs are never exact: directions within this of their lattice angle count as on it.
inline constexpr double kLatticeToleranceDeg = 1.0;
// |R^T R - I| and |det R - 1| bound for a rigid world_to_camera (doubles written with full precision).
inline constexpr double kRigidTolerance = 1e-4;
// | |direction| - 1 | bound for a lamp direction.
inline constexpr double kUnitTolerance = 1e-3;

// The rig as JSON (the whole rig.json document).
nlohmann::json rigToJson(const Rig& rig);

// Parses and validates a rig.json document; file names the source in errors. Throws Failure(Input) naming
// file and field for a missing or malformed field, a non-rigid world_to_camera, a bad K, a non-unit
// direction, directions off an even angular lattice, or a bad missing list.
Rig rigFromJson(const nlohmann::json& document, const std::string& file);

// Checks that the rig's cameras and lamps fall on an even angular lattice and returns it; throws
// Failure(Input) naming file and the field at fault otherwise. rigFromJson calls it.
Lattice validateRigLattice(const Rig& rig, const std::string& file);

// The fields of a rig document that this btfx does not know ("cameras[0].lens"): ignored, as
// capture/FORMAT.md says, and named in a warning by readers.
std::vector<std::string> unknownRigFields(const nlohmann::json& document);

// Reads and validates a rig.json file; the error names the file and field.
Result<Rig> readRigFile(const std::filesystem::path& path);

} // namespace btfx::capture
