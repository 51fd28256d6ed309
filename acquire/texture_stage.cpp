#include "acquire/texture_stage.h"

#include <atomic>
#include <memory>

#include "acquire/database_assembly.h"
#include "acquire/reindex.h"
#include "base/parallel.h"

namespace btfx::acquire {
namespace {

struct ViewImage {
  capture::Slot slot;
  size_t texture = 0;
};

// The present images of view (a, b) with their texture indices, in file order.
std::vector<ViewImage> viewImages(const capture::CaptureSet& set, const format::Grid& grid, int a, int b) {
  std::vector<ViewImage> out;
  for (int g = 0; g < set.rig.lampCircleCount; ++g)
    for (int d = 0; d < int(set.rig.lamps.size()); ++d) {
      const capture::Slot s{a, b, g, d};
      if (!set.rig.isMissing(s)) out.push_back({s, slotTexture(set, grid, s)});
    }
  return out;
}

size_t batchPolygons(const format::Grid& grid, const TextureOptions& o) {
  return PolygonBatch::polygonsForBudget(o.memoryBudgetBytes, grid, 3, o.alpha.enabled);
}

// Samples one image into the batch: every texel of every polygon this view sees.
size_t sampleImage(const cv::Mat& image, const ViewTexels& vt, BoundaryMatte* matte, size_t texture, PolygonBatch& batch) {
  std::unique_ptr<ImageMatte> imageMatte;
  if (matte) imageMatte = std::make_unique<ImageMatte>(*matte, image);
  size_t boundaryTextures = 0;
  for (size_t k = 0; k < vt.count; ++k) {
    if (!vt.usable[k]) continue;
    uint8_t* r = batch.values(k, 0, texture);
    uint8_t* g = batch.values(k, 1, texture);
    uint8_t* b = batch.values(k, 2, texture);
    uint8_t* alpha = matte ? batch.alpha(k, texture) : nullptr;
    bool anyMixed = false;
    for (size_t t = 0; t < vt.texels; ++t) {
      const Projected& q = vt.at[k * vt.texels + t];
      const cv::Vec3f c = bilinear(image, q.u, q.v); // B, G, R
      // Codes are in [0, 255]: adding a half and truncating rounds them.
      r[t] = uint8_t(linearToCode(c[2]) + 0.5f);
      g[t] = uint8_t(linearToCode(c[1]) + 0.5f);
      b[t] = uint8_t(linearToCode(c[0]) + 0.5f);
      if (alpha && vt.mixed[k * vt.texels + t]) {
        alpha[t] = uint8_t(255.0f * imageMatte->alpha(q.u, q.v, c) + 0.5f);
        anyMixed = true;
      }
    }
    batch.setPresent(k, texture);
    boundaryTextures += anyMixed ? 1 : 0;
  }
  return boundaryTextures;
}

} // namespace

size_t textureStageImageReads(const capture::CaptureSet& set, const capture::Mesh& mesh, const TextureOptions& options) {
  const format::Grid grid = databaseGrid(set, options.texelsPerEdge);
  const size_t per = batchPolygons(grid, options);
  const size_t batches = (mesh.triangles.size() + per - 1) / per;
  return batches * (set.rig.slotCount() - set.rig.missing.size());
}

TextureReport writeTextureDatabase(const capture::CaptureSet& set, const capture::Mesh& mesh,
                                   const Silhouettes& silhouettes, const TextureOptions& options,
                                   const std::filesystem::path& path, const std::function<void()>& progress) {
  const capture::Rig& rig = set.rig;
  const format::Grid grid = databaseGrid(set, options.texelsPerEdge);
  format::DatabaseInfo info;
  info.grid = grid;
  info.channels = 3;
  info.format = format::SampleFormat::U8;
  info.hasAlpha = options.alpha.enabled;
  samplingSteps(set, info.stepDegrees);
  info.viewElevationStartDeg = float(set.lattice.viewElevation0Deg);
  info.lightElevationStartDeg = float(set.lattice.lightElevation0Deg);
  info.mesh = databaseMesh(mesh);
  format::DatabaseWriter writer(path, info);

  const std::vector<TexelCoord> lattice = texelLattice(options.texelsPerEdge);
  const std::vector<capture::Vec3> normals = triangleNormals(mesh);
  const size_t P = mesh.triangles.size(), per = batchPolygons(grid, options);
  TextureReport report;
  report.polygons = P;
  report.textures = P * grid.textures();
  std::atomic<size_t> boundaryTextures{0}, decoded{0};

  PolygonBatch batch(grid, 3, options.alpha.enabled, std::min(per, P));
  for (size_t first = 0; first < P; first += per) {
    const size_t count = std::min(per, P - first);
    batch.reset(first, count);
    ++report.batches;
    for (int a = 0; a < rig.turntableCount; ++a)
      for (int b = 0; b < int(rig.cameras.size()); ++b) {
        const cv::Mat1b& mask = silhouettes.at(a, b);
        if (mask.empty()) continue; // every slot of the view is missing: nothing to sample
        const ViewProjection view(rig, a, b);
        const DepthRaster depth(mesh, view);
        std::unique_ptr<BoundaryMatte> matte;
        if (options.alpha.enabled)
          matte = std::make_unique<BoundaryMatte>(mask, capture::loadBackgroundImage(set, b).take(), options.alpha);
        const ViewTexels vt = viewTexels(mesh, normals, lattice, view, depth, mask, matte.get(), first, count, options.sampling);
        report.partial += vt.partial;
        const std::vector<ViewImage> images = viewImages(set, grid, a, b);
        parallelFor(images.size(), options.threads, [&](size_t i) {
          const cv::Mat image = capture::loadCaptureImage(set, images[i].slot).take();
          boundaryTextures += sampleImage(image, vt, matte.get(), images[i].texture, batch);
          ++decoded;
          if (progress) progress();
        });
      }
    for (size_t k = 0; k < count; ++k) {
      for (size_t t = 0; t < grid.textures(); ++t) report.present += batch.present(k, t) ? 1 : 0;
      writer.write(batch.polygon(k));
    }
  }
  writer.commit();
  report.missingSlot = P * rig.missing.size();
  report.unseen = report.textures - report.present - report.missingSlot;
  report.boundaryTextures = boundaryTextures;
  report.imagesDecoded = decoded;
  report.databaseBytes = size_t(std::filesystem::file_size(path));
  return report;
}

} // namespace btfx::acquire
