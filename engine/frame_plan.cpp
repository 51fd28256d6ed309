#include "engine/frame_plan.h"

#include "compress/base/error.h"

namespace btfx::engine {
namespace {

// Sample weights below this contribute under 1/1000 of an 8-bit level to a 255-level texel; they come
// from round-off on lattice points, and skipping them saves a decode.
constexpr float kNegligibleWeight = 1e-6f;

} // namespace

TextureCache::TextureCache(uint32_t slots) : owner_(slots, ~0ull), lastUsed_(slots, 0) {
  if (slots == 0) throw Failure(runtimeError("TextureCache: zero slots"));
}

uint32_t TextureCache::slotFor(uint32_t polygon, uint32_t view, uint32_t light, bool& fresh) {
  const uint64_t k = key(polygon, view, light);
  if (auto it = map_.find(k); it != map_.end()) {
    lastUsed_[it->second] = frame_;
    fresh = false;
    return it->second;
  }
  // Clock sweep over the slots for one not used in this frame: empty slots first come cheaply, and a
  // slot untouched for the longest time is found within one turn.
  const uint32_t n = slots();
  uint32_t best = n;
  for (uint32_t step = 0; step < n; ++step) {
    const uint32_t s = (cursor_ + step) % n;
    if (owner_[s] == ~0ull) {
      best = s;
      break;
    }
    if (lastUsed_[s] != frame_ && (best == n || lastUsed_[s] < lastUsed_[best])) best = s;
  }
  if (best == n)
    throw Failure(runtimeError("the frame needs more than the texture cache's " + std::to_string(n) +
                               " slots; make the cache larger"));
  if (owner_[best] != ~0ull) map_.erase(owner_[best]);
  owner_[best] = k;
  lastUsed_[best] = frame_;
  map_[k] = best;
  cursor_ = (best + 1) % n;
  fresh = true;
  return best;
}

std::vector<VertexSamples> sampleCorners(std::span<const uint32_t> indices, const FrameConditions& c) {
  const size_t triangles = indices.size() / 3;
  std::vector<VertexSamples> samples(triangles * 3);
  const auto lightPhi = uint32_t(c.lights.elevationCount), viewPhi = uint32_t(c.views.elevationCount);
  for (size_t t = 0; t < triangles; ++t) {
    const auto polygon = uint32_t(t);
    for (size_t corner = 0; corner < 3; ++corner) {
      const uint32_t vertex = indices[t * 3 + corner];
      glm::dvec3 toCamera = c.toCamera, toLight = c.toLight;
      if (!c.vertexRotations.empty()) {
        const glm::dmat3 back = glm::transpose(c.vertexRotations[vertex]);
        toCamera = back * toCamera;
        toLight = back * toLight;
      }
      const auto v = latticeNeighbours(c.views, toCamera);
      const auto l = latticeNeighbours(c.lights, toLight);
      VertexSamples& out = samples[t * 3 + corner];
      float total = 0;
      for (size_t i = 0; i < 3; ++i)
        for (size_t j = 0; j < 3; ++j) {
          const size_t n = i * 3 + j;
          out.view[n] = uint32_t(v[i].azimuth) * viewPhi + uint32_t(v[i].elevation);
          out.light[n] = uint32_t(l[j].azimuth) * lightPhi + uint32_t(l[j].elevation);
          const float w = v[i].weight * l[j].weight;
          // A zero-weight sample is never fetched: it takes no slot, no decode and no coefficient work.
          const bool used = w >= kNegligibleWeight && (!c.present || c.present(polygon, out.view[n], out.light[n]));
          out.weight[n] = used ? w : 0.0f;
          total += out.weight[n];
        }
      // Renormalise over the samples that exist; with none, the vertex contributes nothing.
      if (total > 0)
        for (float& w : out.weight) w /= total;
    }
  }
  return samples;
}

FramePlan planFrame(std::span<const uint32_t> indices, const FrameConditions& c, TextureCache& cache) {
  FramePlan plan;
  plan.samples = sampleCorners(indices, c);
  cache.beginFrame();
  for (size_t i = 0; i < plan.samples.size(); ++i) {
    VertexSamples& s = plan.samples[i];
    const auto polygon = uint32_t(i / 3);
    for (size_t n = 0; n < 9; ++n) {
      if (s.weight[n] == 0) continue;
      bool fresh = false;
      s.slot[n] = cache.slotFor(polygon, s.view[n], s.light[n], fresh);
      if (fresh) plan.requests.push_back({polygon, s.view[n], s.light[n], s.slot[n]});
    }
  }
  // Slots used this frame are pinned, so distinct slots are distinct textures.
  std::vector<bool> used(cache.slots(), false);
  for (const VertexSamples& vs : plan.samples)
    for (size_t n = 0; n < 9; ++n)
      if (vs.weight[n] > 0 && !used[vs.slot[n]]) used[vs.slot[n]] = true, ++plan.texturesUsed;
  return plan;
}

} // namespace btfx::engine
