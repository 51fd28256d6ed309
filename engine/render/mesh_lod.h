#pragma once
// Levels of detail of the curved primitives. A sphere or a torus is built at tessellations about sqrt(2)
// apart, finest first, each with its chord error: the largest gap between the smooth surface and its
// triangles (at the middle of a grid cell), in the mesh's units, so the most its outline can be off. A
// frame draws the coarsest level whose chord error, as large as the mesh appears, stays within a pixel
// (or a shadow-map texel): the frame has no anti-aliasing, so a pixel is as fine as an edge is drawn.
// llvmpipe pays for every triangle it sets up (on one thread) and shades whole 4 x 4 blocks: the
// torus and the ball of the post-box table scene at 64 x 32 and 48 x 24 cost it about 0.08 of its
// frame time more than at the 32 x 16 they need there.
#include <span>
#include <vector>

#include "engine/render/mesh.h"

namespace btfx::engine {

struct MeshLevel {
  Mesh mesh;
  double chordError = 0; // mesh units; 0 for flat faces
};

// 96 x 48 down to 12 x 6 (slices x stacks).
std::vector<MeshLevel> sphereLevels(float radius);
// 128 x 64 down to 16 x 8 (around the ring x around the tube).
std::vector<MeshLevel> torusLevels(float major, float minor);
// A mesh with flat faces (or one read from a file): itself, no error.
std::vector<MeshLevel> singleLevel(Mesh mesh);

// The coarsest of the levels (their chord errors, finest first) whose chord error is at most `tolerance`
// pixels where one mesh unit spans `pixelsPerUnit` pixels; the finest where none is.
size_t coarsestLevelWithin(std::span<const double> chordErrors, double pixelsPerUnit, double tolerance = 1.0);

} // namespace btfx::engine
