#pragma once
// Sampling the texel lattice of a batch of polygons from the images of one view (turntable a, camera b).
// Which texels a view sees (facing, depth test, silhouette) depends only on the view, so it is found once
// per view and then every lamp's image is sampled at the same sub-pixel positions (bilinear).
//
// Rule for partly visible textures: a (polygon, view) is usable only if the polygon faces the camera and
// every one of its texels passes the depth test and lies inside the silhouette (or, for a boundary polygon,
// inside the silhouette's alpha band, where alpha is estimated). A texture with any texel that fails is
// marked missing as a whole: the database never holds made-up samples, and the renderer's blend of the
// neighbouring lattice samples (missing samples renormalised) fills it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "acquire/alpha.h"
#include "format/texel_lattice.h"
#include "acquire/visibility.h"

namespace btfx::acquire {

using format::TexelCoord;
using format::texelCount;
using format::texelIndex;
using format::texelLattice;

// The object-frame point of a texel on triangle t of mesh.
capture::Vec3 texelPoint(const capture::Mesh& mesh, size_t triangle, TexelCoord s);

struct SamplingOptions {
  float depthTolerance = 0.01f; // relative depth: a texel up to 1% behind the raster counts as the surface
  float boundaryDeg = 70;       // polygons seen more obliquely than this are boundary polygons (paper 5.2)
};

struct ViewTexels {
  size_t first = 0, count = 0, texels = 0; // polygons [first, first + count)
  std::vector<Projected> at;               // [polygon - first][texel]
  std::vector<uint8_t> usable;             // per polygon
  std::vector<uint8_t> boundary;           // per polygon: normal more than boundaryDeg from the view direction
  std::vector<uint8_t> mixed;              // per texel: in the alpha band of a boundary polygon
  size_t partial = 0;                      // polygons facing with some but not all texels seen
};

// Per-triangle unit geometric normals (counter-clockwise seen from outside).
std::vector<capture::Vec3> triangleNormals(const capture::Mesh& mesh);

ViewTexels viewTexels(const capture::Mesh& mesh, const std::vector<capture::Vec3>& normals,
                      const std::vector<TexelCoord>& lattice, const ViewProjection& view, const DepthRaster& depth,
                      const cv::Mat1b& silhouette, const BoundaryMatte* matte, size_t first, size_t count,
                      const SamplingOptions& options);

// Bilinear sample of a CV_32FC3 image at pixel coordinates (u, v), clamped to the border.
cv::Vec3f bilinear(const cv::Mat& image, float u, float v);

// Linear [0, 1] to an 8-bit sRGB camera code in [0, 255] (table, within 0.01 codes of the exact curve).
float linearToCode(float linear);

} // namespace btfx::acquire
