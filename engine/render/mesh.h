#pragma once
// Triangle meshes on the CPU in the layout the GPU pulls vertices from (shaders/layout.h MeshVertex),
// and the analytic primitives that test scenes use. Winding: counter-clockwise seen from outside.
#include <cstdint>
#include <vector>

#include "shaders/layout.h"

namespace btfx::engine {

struct Mesh {
  std::vector<gpu::MeshVertex> vertices;
  std::vector<uint32_t> indices; // three a triangle
};

// A torus about the y axis: ring radius `major`, tube radius `minor`; segments around each circle.
Mesh makeTorus(float major, float minor, uint32_t majorSegments, uint32_t minorSegments);
// A UV sphere of `radius` about the origin.
Mesh makeSphere(float radius, uint32_t slices, uint32_t stacks);

} // namespace btfx::engine
