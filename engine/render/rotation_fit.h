#pragma once
// The rotation that best maps a set of directions onto another (Arun, Huang and Blostein 1987, "Least-
// squares fitting of two 3-D point sets"): R minimising sum_i |b_i - R a_i|^2 over rotations, from the SVD
// of H = sum_i a_i b_i^T, with the reflection case (det < 0) corrected. Used for the per-vertex rotation
// R_d of a deformed mesh (paper 5.1) from the vertex normal and its edge directions before and after.
#include <span>

#include <glm/glm.hpp>

namespace btfx::engine {

struct RotationFit {
  glm::dmat3 rotation{1.0};
  int pairsUsed = 0;     // pairs with both vectors non-degenerate
  bool determined = true; // false when the used pairs span less than two directions (rotation not unique)
};

// Pairs whose vectors have length below 1e-12 (degenerate edges) are skipped; the others are normalised.
// With no usable pair the identity is returned and determined is false.
RotationFit fitRotation(std::span<const glm::dvec3> before, std::span<const glm::dvec3> after);

} // namespace btfx::engine
