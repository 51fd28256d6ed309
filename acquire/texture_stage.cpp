#include "acquire/texture_stage.h"

#include <atomic>
#include <memory>

#include "acquire/database_assembly.h"
#include "acquire/reindex.h"
#include "acquire/texture_spill.h"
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

// Samples polygon k of vt from one image: its Nt codes per channel into r, g and b and, where alpha is
// set, the alpha of its texels in the matte's band (others are left as they are). Returns whether any
// texel was in the band.
bool samplePolygon(const cv::Mat& image, const ViewTexels& vt, size_t k, ImageMatte* matte, uint8_t* r, uint8_t* g,
                   uint8_t* b, uint8_t* alpha) {
  bool anyMixed = false;
  for (size_t t = 0; t < vt.texels; ++t) {
    const Projected& q = vt.at[k * vt.texels + t];
    const cv::Vec3f c = bilinear(image, q.u, q.v); // B, G, R
    // Codes are in [0, 255]: adding a half and truncating rounds them.
    r[t] = uint8_t(linearToCode(c[2]) + 0.5f);
    g[t] = uint8_t(linearToCode(c[1]) + 0.5f);
    b[t] = uint8_t(linearToCode(c[0]) + 0.5f);
    if (alpha && vt.mixed[k * vt.texels + t]) {
      alpha[t] = uint8_t(255.0f * matte->alpha(q.u, q.v, c) + 0.5f);
      anyMixed = true;
    }
  }
  return anyMixed;
}

// Samples one image into the batch: every texel of every polygon this view sees.
size_t sampleImage(const cv::Mat& image, const ViewTexels& vt, BoundaryMatte* matte, size_t texture, PolygonBatch& batch) {
  std::unique_ptr<ImageMatte> imageMatte;
  if (matte) imageMatte = std::make_unique<ImageMatte>(*matte, image);
  size_t boundaryTextures = 0;
  for (size_t k = 0; k < vt.count; ++k) {
    if (!vt.usable[k]) continue;
    const bool mixed = samplePolygon(image, vt, k, imageMatte.get(), batch.values(k, 0, texture),
                                     batch.values(k, 1, texture), batch.values(k, 2, texture),
                                     matte ? batch.alpha(k, texture) : nullptr);
    batch.setPresent(k, texture);
    boundaryTextures += mixed ? 1 : 0;
  }
  return boundaryTextures;
}

// Samples one image into spill records (vt covers every polygon): R, G, B codes then alpha codes (255
// outside the band), for the view's usable polygons in order.
size_t sampleImageRecords(const cv::Mat& image, const ViewTexels& vt, BoundaryMatte* matte, std::vector<uint8_t>& records) {
  std::unique_ptr<ImageMatte> imageMatte;
  if (matte) imageMatte = std::make_unique<ImageMatte>(*matte, image);
  const size_t n = vt.texels, recordBytes = n * (matte ? 4 : 3);
  size_t boundaryTextures = 0;
  uint8_t* out = records.data();
  for (size_t k = 0; k < vt.count; ++k) {
    if (!vt.usable[k]) continue;
    uint8_t* alpha = matte ? out + 3 * n : nullptr;
    if (alpha) std::fill(alpha, alpha + n, uint8_t(255));
    boundaryTextures += samplePolygon(image, vt, k, imageMatte.get(), out, out + n, out + 2 * n, alpha) ? 1 : 0;
    out += recordBytes;
  }
  return boundaryTextures;
}

// What one view needs for sampling every polygon: the polygons' texel positions (projection, depth test,
// silhouette) and, with alpha, the matte of its silhouette.
struct ViewSampling {
  std::unique_ptr<BoundaryMatte> matte;
  ViewTexels texels;
};

ViewSampling prepareView(const capture::CaptureSet& set, const capture::Mesh& mesh, const std::vector<capture::Vec3>& normals,
                         const std::vector<TexelCoord>& lattice, const cv::Mat1b& mask, int a, int b,
                         const TextureOptions& options) {
  const ViewProjection view(set.rig, a, b);
  const DepthRaster depth(mesh, view);
  ViewSampling s;
  if (options.alpha.enabled)
    s.matte = std::make_unique<BoundaryMatte>(mask, capture::loadBackgroundImage(set, b).take(), options.alpha);
  s.texels = viewTexels(mesh, normals, lattice, view, depth, mask, s.matte.get(), 0, mesh.triangles.size(), options.sampling);
  return s;
}

} // namespace

size_t textureStageImageReads(const capture::CaptureSet& set) {
  return set.rig.slotCount() - set.rig.missing.size(); // every present image once, in memory or through the spill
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
  // Through the spill, a batch's size no longer costs decodes (only reads of the spill), so it takes a
  // quarter of the budget: the stage's peak stays well inside the budget with the silhouettes beside it.
  const size_t capacity = per >= P ? P : std::max<size_t>(1, per / 4);
  PolygonBatch batch(grid, 3, options.alpha.enabled, capacity);
  const auto writeBatch = [&](size_t count) {
    for (size_t k = 0; k < count; ++k) {
      for (size_t t = 0; t < grid.textures(); ++t) report.present += batch.present(k, t) ? 1 : 0;
      batch.write(k, writer);
    }
  };

  if (per >= P) { // one batch: sample every image straight into memory
    batch.reset(0, P);
    report.batches = 1;
    for (int a = 0; a < rig.turntableCount; ++a)
      for (int b = 0; b < int(rig.cameras.size()); ++b) {
        const cv::Mat1b& mask = silhouettes.at(a, b);
        if (mask.empty()) continue; // every slot of the view is missing: nothing to sample
        ViewSampling view = prepareView(set, mesh, normals, lattice, mask, a, b, options);
        report.partial += view.texels.partial;
        const std::vector<ViewImage> images = viewImages(set, grid, a, b);
        parallelFor(images.size(), options.threads, [&](size_t i) {
          const cv::Mat image = capture::loadCaptureImage(set, images[i].slot).take();
          boundaryTextures += sampleImage(image, view.texels, view.matte.get(), images[i].texture, batch);
          ++decoded;
          if (progress) progress();
        });
      }
    writeBatch(P);
  } else { // several batches: every image once into the spill file, then read back batch by batch
    const size_t recordBytes = grid.texels * (options.alpha.enabled ? 4 : 3);
    TextureSpill spill(path, P, recordBytes);
    for (int a = 0; a < rig.turntableCount; ++a)
      for (int b = 0; b < int(rig.cameras.size()); ++b) {
        const cv::Mat1b& mask = silhouettes.at(a, b);
        if (mask.empty()) continue;
        ViewSampling view = prepareView(set, mesh, normals, lattice, mask, a, b, options);
        report.partial += view.texels.partial;
        const std::vector<ViewImage> images = viewImages(set, grid, a, b);
        std::vector<size_t> textures;
        for (const ViewImage& im : images) textures.push_back(im.texture);
        const size_t v = spill.reserveView(view.texels.usable, textures);
        parallelFor(images.size(), options.threads, [&](size_t i) {
          const cv::Mat image = capture::loadCaptureImage(set, images[i].slot).take();
          std::vector<uint8_t> records(spill.viewPolygons(v) * recordBytes);
          boundaryTextures += sampleImageRecords(image, view.texels, view.matte.get(), records);
          spill.write(v, images[i].texture, records);
          ++decoded;
          if (progress) progress();
        });
      }
    report.spillBytes = spill.bytesWritten();
    const size_t n = grid.texels;
    for (size_t first = 0; first < P; first += capacity) {
      const size_t count = std::min(capacity, P - first);
      batch.reset(first, count);
      ++report.batches;
      spill.readBatch(first, count, [&](size_t p, size_t texture, const uint8_t* record) {
        const size_t k = p - first;
        for (size_t c = 0; c < 3; ++c) std::copy(record + c * n, record + (c + 1) * n, batch.values(k, c, texture));
        if (options.alpha.enabled) std::copy(record + 3 * n, record + 4 * n, batch.alpha(k, texture));
        batch.setPresent(k, texture);
      });
      writeBatch(count);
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
