#include "engine/render/decode_prefetch.h"

#include <algorithm>
#include <cmath>

#include "engine/render/frame_plan.h"

namespace btfx::engine {
namespace {

struct Motion {
  glm::dvec3 axis{0, 1, 0};
  double angle = 0; // radians per frame
};

Motion motionBetween(const glm::dvec3& from, const glm::dvec3& to) {
  const glm::dvec3 c = glm::cross(from, to);
  const double s = glm::length(c);
  if (s < 1e-12) return {}; // no motion (or a half turn, which the horizon check drops)
  return {c / s, std::atan2(s, glm::dot(from, to))};
}

// v turned by `angle` about the unit axis (Rodrigues).
glm::dvec3 turned(const glm::dvec3& v, const Motion& m, double frames) {
  const double a = m.angle * frames, c = std::cos(a), s = std::sin(a);
  return v * c + glm::cross(m.axis, v) * s + m.axis * glm::dot(m.axis, v) * (1 - c);
}

// The (view, light) lattice samples a frame at these directions blends (weights not negligible), as
// texture numbers view << 16 | light.
std::vector<uint32_t> samplePairs(const FrameConditions& c, const glm::dvec3& toCamera, const glm::dvec3& toLight) {
  const auto v = latticeNeighbours(c.views, toCamera);
  const auto l = latticeNeighbours(c.lights, toLight);
  const auto viewPhi = uint32_t(c.views.elevationCount), lightPhi = uint32_t(c.lights.elevationCount);
  std::vector<uint32_t> pairs;
  for (const LatticeSample& a : v)
    for (const LatticeSample& b : l)
      if (a.weight * b.weight >= kNegligibleSampleWeight)
        pairs.push_back(((uint32_t(a.azimuth) * viewPhi + uint32_t(a.elevation)) << 16) |
                        (uint32_t(b.azimuth) * lightPhi + uint32_t(b.elevation)));
  return pairs;
}

} // namespace

size_t DecodePrefetch::plan(std::span<const uint32_t> indices, const FrameConditions& c, TextureCache& cache,
                            std::vector<gpu::DecodeRequest>& requests) {
  if (!options_.enabled || !c.vertexRotations.empty()) { // per-vertex conditions: not predicted
    reset();
    return 0;
  }
  const glm::dvec3 camera = glm::normalize(c.toCamera), light = glm::normalize(c.toLight);
  const std::optional<glm::dvec3> lastCamera = camera_, lastLight = light_;
  camera_ = camera, light_ = light;
  if (!lastCamera) return 0;
  const Motion cameraMotion = motionBetween(*lastCamera, camera), lightMotion = motionBetween(*lastLight, light);
  const double fastest = std::max(cameraMotion.angle, lightMotion.angle);
  const double horizon = glm::radians(options_.horizonDegrees);
  if (fastest < 1e-7 || fastest > horizon) return 0; // still, or a jump: nothing to predict
  const int frames = std::min(options_.horizonFrames, int(horizon / fastest));

  // The samples each coming frame adds to those of this frame, with the frame (1 = the next) that first needs them.
  std::vector<uint32_t> seen = samplePairs(c, camera, light);
  std::vector<std::pair<int, uint32_t>> upcoming;
  for (int k = 1; k <= frames; ++k)
    for (const uint32_t pair : samplePairs(c, turned(camera, cameraMotion, k), turned(light, lightMotion, k)))
      if (std::find(seen.begin(), seen.end(), pair) == seen.end()) seen.push_back(pair), upcoming.push_back({k, pair});
  if (upcoming.empty()) return 0;

  // The textures those samples need for the triangles visible now, earliest need first (and a polygon's
  // textures of the same frame together: a raw database reads a polygon's record once for them); then
  // the least steady rate that meets every need: the largest (textures needed by frame k) / k, this
  // frame included.
  const size_t triangles = indices.size() / 3;
  std::vector<gpu::DecodeRequest> pending;
  size_t rate = 0, first = 0; // pending[first..] are the textures of the frame being listed
  for (size_t u = 0; u < upcoming.size(); ++u) {
    const uint32_t view = upcoming[u].second >> 16, lamp = upcoming[u].second & 0xffffu;
    for (uint32_t t = 0; t < triangles; ++t) {
      if (!c.visible.empty() && !c.visible[t]) continue;
      if (cache.contains(t, view, lamp) || (c.present && !c.present(t, view, lamp))) continue;
      pending.push_back({t, view, lamp, 0});
    }
    if (u + 1 == upcoming.size() || upcoming[u + 1].first != upcoming[u].first) {
      std::stable_sort(pending.begin() + ptrdiff_t(first), pending.end(),
                       [](const gpu::DecodeRequest& a, const gpu::DecodeRequest& b) { return a.polygon < b.polygon; });
      first = pending.size();
      rate = std::max(rate, (pending.size() + size_t(upcoming[u].first) - 1) / size_t(upcoming[u].first));
    }
  }
  size_t taken = 0;
  for (; taken < std::min(rate, pending.size()) && cache.canClaim(); ++taken) {
    gpu::DecodeRequest r = pending[taken];
    bool fresh = false;
    r.slot = cache.slotFor(r.polygon, r.view, r.light, fresh);
    requests.push_back(r);
  }
  return taken;
}

} // namespace btfx::engine
