#include "engine/render/frame_plan.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"

namespace btfx::engine {
namespace {

glm::dvec3 latticeDirection(const DirectionLattice& lattice, uint32_t index) {
  const double azimuth = double(index / uint32_t(lattice.elevationCount)) * lattice.azimuthStep;
  const double elevation = lattice.elevationStart + double(index % uint32_t(lattice.elevationCount)) * lattice.elevationStep;
  const double a = glm::radians(azimuth), e = glm::radians(elevation);
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

struct NearestSample {
  bool found = false;
  uint32_t view = 0, light = 0;
};

// The captured (view, light) texture of a polygon closest to the conditions: the smallest sum of the
// angles between the view directions and between the light directions.
NearestSample nearestPresent(const FrameConditions& c, uint32_t polygon, const glm::dvec3& toCamera, const glm::dvec3& toLight) {
  const uint32_t views = uint32_t(c.views.azimuthCount * c.views.elevationCount);
  const uint32_t lights = uint32_t(c.lights.azimuthCount * c.lights.elevationCount);
  const glm::dvec3 eye = glm::normalize(toCamera), lamp = glm::normalize(toLight);
  std::vector<double> lightAngle(lights);
  for (uint32_t l = 0; l < lights; ++l)
    lightAngle[l] = std::acos(std::clamp(glm::dot(lamp, latticeDirection(c.lights, l)), -1.0, 1.0));
  NearestSample best;
  double bestAngle = 1e30;
  for (uint32_t v = 0; v < views; ++v) {
    const double viewAngle = std::acos(std::clamp(glm::dot(eye, latticeDirection(c.views, v)), -1.0, 1.0));
    if (viewAngle >= bestAngle) continue;
    for (uint32_t l = 0; l < lights; ++l)
      if (viewAngle + lightAngle[l] < bestAngle && c.present(polygon, v, l))
        best = {true, v, l}, bestAngle = viewAngle + lightAngle[l];
  }
  return best;
}

} // namespace

std::vector<VertexSamples> sampleCorners(std::span<const uint32_t> indices, const FrameConditions& c) {
  const size_t triangles = indices.size() / 3;
  std::vector<VertexSamples> samples(triangles * 3);
  const auto lightPhi = uint32_t(c.lights.elevationCount), viewPhi = uint32_t(c.views.elevationCount);
  // Without deformation every vertex sees the same directions in the object frame: one lattice lookup.
  const bool rotated = !c.vertexRotations.empty();
  const auto sharedViews = latticeNeighbours(c.views, c.toCamera);
  const auto sharedLights = latticeNeighbours(c.lights, c.toLight);
  for (size_t t = 0; t < triangles; ++t) {
    const auto polygon = uint32_t(t);
    if (!c.visible.empty() && !c.visible[t]) continue; // weights stay 0: no samples
    for (size_t corner = 0; corner < 3; ++corner) {
      if (!rotated && corner > 0) { // same directions and polygon: the same samples as corner 0
        samples[t * 3 + corner] = samples[t * 3];
        continue;
      }
      const uint32_t vertex = indices[t * 3 + corner];
      glm::dvec3 toCamera = c.toCamera, toLight = c.toLight;
      if (rotated) {
        const glm::dmat3 back = glm::transpose(c.vertexRotations[vertex]);
        toCamera = back * toCamera;
        toLight = back * toLight;
      }
      const auto v = rotated ? latticeNeighbours(c.views, toCamera) : sharedViews;
      const auto l = rotated ? latticeNeighbours(c.lights, toLight) : sharedLights;
      VertexSamples& out = samples[t * 3 + corner];
      float total = 0;
      for (size_t i = 0; i < 3; ++i)
        for (size_t j = 0; j < 3; ++j) {
          const size_t n = i * 3 + j;
          out.view[n] = uint32_t(v[i].azimuth) * viewPhi + uint32_t(v[i].elevation);
          out.light[n] = uint32_t(l[j].azimuth) * lightPhi + uint32_t(l[j].elevation);
          const float w = v[i].weight * l[j].weight;
          // A zero-weight sample is never fetched: it takes no slot, no decode and no coefficient work.
          const bool used = w >= kNegligibleSampleWeight && (!c.present || c.present(polygon, out.view[n], out.light[n]));
          out.weight[n] = used ? w : 0.0f;
          total += out.weight[n];
        }
      // Renormalise over the samples that exist.
      if (total > 0) {
        for (float& w : out.weight) w /= total;
        continue;
      }
      // None of the nine exists (the paper's blank diagonal: a lamp behind the camera, near the
      // specular direction): the nearest captured texture stands in, rather than black.
      if (c.present) {
        const NearestSample nearest = nearestPresent(c, polygon, toCamera, toLight);
        if (nearest.found) {
          out.view[0] = nearest.view, out.light[0] = nearest.light, out.weight[0] = 1.0f;
        }
      }
    }
  }
  return samples;
}

// A cache slot for every used sample of the plan, and a decode request for each texture new to the cache.
static void assignSlots(FramePlan& plan, TextureCache& cache) {
  for (size_t i = 0; i < plan.samples.size(); ++i) {
    VertexSamples& s = plan.samples[i];
    const auto polygon = uint32_t(i / 3);
    const VertexSamples* first = i % 3 == 0 ? nullptr : &plan.samples[i - i % 3]; // the triangle's corner 0
    for (size_t n = 0; n < 9; ++n) {
      if (s.weight[n] == 0) continue;
      if (first && first->weight[n] != 0 && first->view[n] == s.view[n] && first->light[n] == s.light[n]) {
        s.slot[n] = first->slot[n]; // corners sharing a texture share its slot: one lookup
        continue;
      }
      bool fresh = false;
      s.slot[n] = cache.slotFor(polygon, s.view[n], s.light[n], fresh);
      if (fresh) plan.requests.push_back({polygon, s.view[n], s.light[n], s.slot[n]});
    }
  }
}

FramePlan planFrame(std::span<const uint32_t> indices, const FrameConditions& c, TextureCache& cache) {
  FramePlan plan;
  plan.samples = sampleCorners(indices, c);
  cache.beginFrame();
  try {
    assignSlots(plan, cache);
  } catch (...) {
    for (const gpu::DecodeRequest& r : plan.requests) cache.discard(r.slot); // claimed, never decoded
    throw;
  }
  // Slots used this frame are pinned, so distinct slots are distinct textures.
  std::vector<bool> used(cache.slots(), false);
  for (const VertexSamples& vs : plan.samples)
    for (size_t n = 0; n < 9; ++n)
      if (vs.weight[n] > 0 && !used[vs.slot[n]]) used[vs.slot[n]] = true, ++plan.texturesUsed;
  return plan;
}

} // namespace btfx::engine
