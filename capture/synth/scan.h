#pragma once
// A simulated range scan of a built-in object: the true mesh in a random rigid pose with range noise along
// the surface normal, as a scanner delivers it (its own coordinate frame, no colour).
#include <cstdint>

#include <Eigen/Core>

#include "capture/geometry/mesh.h"

namespace btfx::capture {

// Range noise of the simulated scanner, in object units (object radius ~1): a good structured-light scanner.
inline constexpr double kScanNoiseSigma = 0.002;

// Returns the scan and sets scanToObject, the rigid transform taking scan coordinates to the object frame
// (for checking an alignment). Deterministic for a seed.
Mesh simulateScan(const Mesh& mesh, uint64_t seed, Eigen::Matrix4d& scanToObject);

} // namespace btfx::capture
