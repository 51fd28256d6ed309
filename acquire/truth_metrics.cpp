#include "acquire/truth_metrics.h"

#include <cmath>
#include <vector>

#include "acquire/mesh_io.h"
#include "acquire/reindex.h"
#include "acquire/texture_sampler.h"
#include "acquire/visibility.h"
#include "capture/render/brdf.h"
#include "capture/render/camera_encode.h"
#include "base/parallel.h"
#include "capture/render/scene.h"
#include "base/json.h"
#include "format/btf_database.h"
#include "image/srgb.h"

namespace btfx::acquire {
namespace {

// As the platform's renderer offsets shadow rays (capture/render/view_render.cpp).
constexpr float kShadowOffset = 2e-4f;

struct TruthPoint {
  bool hit = false;
  capture::Vec3 position, geometric, view;
  capture::Surface surface;
};

TruthPoint trace(const capture::Scene& scene, capture::Vec3 eye, capture::Vec3 target) {
  TruthPoint out;
  const capture::Ray ray{eye, target - eye};
  capture::Hit h;
  if (!scene.bvh().closest(ray, 0.0f, 1e30f, h)) return out;
  out.hit = true;
  const capture::Vec3 p = ray.origin + ray.direction * h.t;
  out.view = capture::normalize(-ray.direction);
  out.geometric = scene.geometricNormal(h.triangle);
  if (capture::dot(out.geometric, out.view) < 0) out.geometric = -out.geometric;
  capture::Vec3 n = scene.shadingNormal(h);
  if (capture::dot(n, out.view) < 0) n = capture::normalize(n - out.view * (1.01f * capture::dot(n, out.view)));
  out.surface = scene.object().material->at(p, n);
  out.position = p + out.geometric * kShadowOffset;
  return out;
}

capture::Vec3 shade(const capture::Scene& scene, const TruthPoint& s, capture::Vec3 light) {
  const capture::Lighting& lighting = scene.lighting();
  capture::Vec3 radiance = s.surface.albedo * lighting.ambient;
  if (capture::dot(s.surface.normal, light) > 0 && capture::dot(s.geometric, light) > -0.2f &&
      !scene.bvh().occluded({s.position, light}, 0.0f, 1e30f))
    radiance += capture::reflectedCosine(s.surface, s.surface.normal, s.view, light) * lighting.lampIrradiance;
  return radiance;
}

struct Sums {
  double squared = 0, absolute = 0, opaqueSquared = 0;
  size_t samples = 0, textures = 0, opaqueSamples = 0;
};

} // namespace

Result<TextureTruthError> textureErrorAgainstTruth(const std::filesystem::path& database, const capture::CaptureSet& set,
                                                   const std::filesystem::path& truthDir, size_t probePolygons,
                                                   int threads) {
  try {
    const nlohmann::json indexJson = readJsonFile(truthDir / "truth.json");
    const nlohmann::json materialJson = readJsonFile(truthDir / "material.json");
    const JsonField index(indexJson, (truthDir / "truth.json").string());
    const JsonField material(materialJson, (truthDir / "material.json").string());
    const std::string object = index["object"].string();
    const int triangles = int(index["triangles"].integer(capture::kMinTriangles, capture::kMaxTriangles));
    Result<capture::Mesh> trueMesh = readMesh(truthDir / "mesh.ply");
    if (!trueMesh) return trueMesh.error();
    capture::Object truth = capture::makeBuiltinObject(object, triangles);
    truth.mesh = std::move(trueMesh.value());
    capture::Lighting lighting;
    lighting.lampIrradiance = float(material["lamp_irradiance"].number());
    lighting.ambient = float(material["ambient"].number());
    const capture::Scene scene(std::move(truth), lighting);

    Result<format::DatabaseReader> opened = format::DatabaseReader::open(database);
    if (!opened) return opened.error();
    format::DatabaseReader& db = opened.value();
    const format::DatabaseInfo& info = db.info();
    capture::Mesh mesh;
    for (size_t i = 0; i < info.mesh.vertexCount(); ++i)
      mesh.positions.push_back({info.mesh.positions[3 * i], info.mesh.positions[3 * i + 1], info.mesh.positions[3 * i + 2]});
    for (size_t i = 0; i < info.mesh.triangleCount(); ++i)
      mesh.triangles.push_back({info.mesh.indices[3 * i], info.mesh.indices[3 * i + 1], info.mesh.indices[3 * i + 2]});
    const format::Grid& grid = info.grid;
    size_t side = 1;
    while (texelCount(side) < grid.texels) ++side;
    const std::vector<TexelCoord> lattice = texelLattice(side);
    const size_t T = grid.textures(), n = grid.texels, P = info.polygonCount();

    TextureTruthError out;
    size_t missing = 0;
    for (size_t p = 0; p < P; ++p) {
      const format::PolygonTextures rec = db.read(p).take();
      for (size_t t = 0; t < T; ++t) missing += rec.present[t] ? 0 : 1;
    }
    out.missingFraction = double(missing) / double(P * T);
    out.unseenFraction = double(missing - P * set.rig.missing.size()) / double(P * T);

    const size_t probes = std::min(probePolygons, P);
    out.probePolygons = probes;
    std::vector<format::PolygonTextures> records;
    std::vector<size_t> polygons;
    for (size_t i = 0; i < probes; ++i) {
      polygons.push_back(i * P / probes);
      records.push_back(db.read(polygons.back()).take());
    }
    const std::vector<capture::Slot> slots = set.rig.allSlots();
    std::vector<Sums> sums(probes);
    parallelFor(probes, threads, [&](size_t i) {
      const size_t p = polygons[i];
      const format::PolygonTextures& rec = records[i];
      Sums& s = sums[i];
      std::vector<uint8_t> counted(T, 0);
      for (int a = 0; a < set.rig.turntableCount; ++a)
        for (int b = 0; b < int(set.rig.cameras.size()); ++b) {
          const ViewProjection view(set.rig, a, b);
          std::vector<TruthPoint> points;
          for (const capture::Slot& slot : slots) {
            if (slot.a != a || slot.b != b || set.rig.isMissing(slot)) continue;
            const size_t t = slotTexture(set, grid, slot);
            if (!rec.present[t]) continue;
            if (points.empty())
              for (size_t k = 0; k < n; ++k) points.push_back(trace(scene, view.cameraCentreObject(), texelPoint(mesh, p, lattice[k])));
            const Eigen::Vector3d l = capture::lightDirectionObject(set.rig, slot);
            const capture::Vec3 light{float(l.x()), float(l.y()), float(l.z())};
            for (size_t k = 0; k < n; ++k) {
              if (!points[k].hit) continue;
              const capture::Vec3 c = shade(scene, points[k], light);
              for (int ch = 0; ch < 3; ++ch) {
                const double truthCode = 255.0 * image::linearToSrgb(c[ch]);
                const double e = double(rec.values[(size_t(ch) * T + t) * n + k]) - truthCode;
                s.squared += e * e;
                s.absolute += std::abs(e);
                ++s.samples;
                if (rec.alpha.empty() || rec.alpha[t * n + k] >= 1.0f) {
                  s.opaqueSquared += e * e;
                  ++s.opaqueSamples;
                }
              }
            }
            if (!counted[t]) ++s.textures;
            counted[t] = 1;
          }
        }
    });
    Sums total;
    for (const Sums& s : sums) {
      total.squared += s.squared;
      total.absolute += s.absolute;
      total.samples += s.samples;
      total.opaqueSquared += s.opaqueSquared;
      total.opaqueSamples += s.opaqueSamples;
      total.textures += s.textures;
    }
    out.comparedTextures = total.textures;
    if (total.samples) {
      out.rmsCodes = std::sqrt(total.squared / double(total.samples));
      out.meanAbsCodes = total.absolute / double(total.samples);
      out.opaqueRmsCodes = total.opaqueSamples ? std::sqrt(total.opaqueSquared / double(total.opaqueSamples)) : 0;
      out.opaqueFraction = double(total.opaqueSamples) / double(total.samples);
    }
    return out;
  } catch (const Failure& f) {
    return f.error();
  }
}

} // namespace btfx::acquire
