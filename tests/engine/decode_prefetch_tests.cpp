#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <tuple>

#include "engine/render/decode_prefetch.h"
#include "engine/render/frame_plan.h"

using namespace btfx;

namespace {

glm::dvec3 direction(double azimuthDeg, double elevationDeg) {
  const double a = azimuthDeg * std::numbers::pi / 180, e = elevationDeg * std::numbers::pi / 180;
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

// The paper's lattices; the camera at (azimuth, 20 degrees elevation), the light fixed.
engine::FrameConditions orbitConditions(double azimuth) {
  engine::FrameConditions c;
  c.views = {12, 30, 3, 0, 30};
  c.lights = {12, 30, 6, -60, 30};
  c.toCamera = direction(azimuth, 20);
  c.toLight = direction(60, 40);
  return c;
}

// A strip of `triangles` triangles (their corners share conditions, as on an undeformed mesh).
std::vector<uint32_t> strip(uint32_t triangles) {
  std::vector<uint32_t> indices;
  for (uint32_t t = 0; t < triangles; ++t) indices.insert(indices.end(), {t, t + 1, t + 2});
  return indices;
}

struct Orbit {
  size_t worstOwn = 0;     // most textures a frame had to decode for itself (after the second)
  size_t worstTotal = 0;   // most textures decoded in a frame, its own and ahead (after the second)
  size_t decoded = 0;      // all textures decoded, the first frame's included
  size_t aheadUnused = 0;  // textures decoded ahead that no frame of the orbit used
};

// Plans `frames` frames of a camera orbiting `degreesPerFrame` a frame from azimuth 0 (so it passes over
// lattice views exactly), with or without decoding ahead.
Orbit orbit(uint32_t triangles, int frames, double degreesPerFrame, bool prefetch) {
  const std::vector<uint32_t> indices = strip(triangles);
  engine::TextureCache cache(triangles * 9 * 4);
  engine::DecodePrefetch ahead({.enabled = prefetch});
  std::set<std::tuple<uint32_t, uint32_t, uint32_t>> used, prefetched;
  Orbit o;
  for (int f = 0; f < frames; ++f) {
    const engine::FrameConditions c = orbitConditions(degreesPerFrame * f);
    engine::FramePlan plan = engine::planFrame(indices, c, cache);
    const size_t own = plan.requests.size();
    const size_t extra = ahead.plan(indices, c, cache, plan.requests);
    CHECK(plan.requests.size() == own + extra);
    for (const engine::VertexSamples& s : plan.samples)
      for (size_t n = 0; n < 9; ++n)
        if (s.weight[n] > 0) used.insert({uint32_t(&s - plan.samples.data()) / 3, s.view[n], s.light[n]});
    std::set<std::tuple<uint32_t, uint32_t, uint32_t>> distinct;
    for (size_t i = 0; i < plan.requests.size(); ++i) {
      const gpu::DecodeRequest& r = plan.requests[i];
      CHECK(distinct.insert({r.polygon, r.view, r.light}).second); // nothing is decoded twice in a frame
      if (i >= own) prefetched.insert({r.polygon, r.view, r.light});
    }
    o.decoded += plan.requests.size();
    if (f > 1) o.worstOwn = std::max(o.worstOwn, own), o.worstTotal = std::max(o.worstTotal, plan.requests.size());
  }
  for (const auto& t : prefetched) o.aheadUnused += used.count(t) == 0;
  return o;
}

} // namespace

TEST_CASE("decoding ahead spreads a lattice-cell crossing over the frames before it") {
  // 2 degrees a frame over 60 frames: the camera crosses 4 view cells and sits on 5 lattice views.
  const uint32_t triangles = 100;
  const Orbit plain = orbit(triangles, 60, 2, false);
  const Orbit ahead = orbit(triangles, 60, 2, true);
  // Without it a crossing decodes a new view sample for every triangle in one frame, under each of the
  // light's samples (two here: the light sits on a lattice azimuth).
  CHECK(plain.worstOwn >= triangles * 2);
  // With it, frames after the second (the first with a motion to predict from) find their textures
  // decoded, and no frame decodes more than a fifth of a crossing.
  CHECK(ahead.worstOwn == 0);
  CHECK(ahead.worstTotal <= triangles * 2 / 5);
  // It decodes what the orbit goes on to use: the textures ahead of the last frames' horizon are the
  // only ones left unused.
  CHECK(ahead.decoded <= plain.decoded + triangles * 3 * 2);
  CHECK(ahead.aheadUnused <= triangles * 3 * 2);
}

TEST_CASE("a still camera, a jump and a deformed mesh decode nothing ahead; a full cache takes nothing") {
  const std::vector<uint32_t> indices = strip(10);
  engine::TextureCache cache(10 * 9 * 4);
  engine::DecodePrefetch ahead;
  std::vector<gpu::DecodeRequest> requests;
  const engine::FrameConditions still = orbitConditions(40);
  CHECK(ahead.plan(indices, still, cache, requests) == 0); // no motion seen yet
  CHECK(ahead.plan(indices, still, cache, requests) == 0); // still
  CHECK(ahead.plan(indices, orbitConditions(100), cache, requests) == 0); // 60 degrees in a frame: a jump
  CHECK(requests.empty());
  engine::FrameConditions deformed = orbitConditions(102);
  const std::vector<glm::dmat3> rotations(12, glm::dmat3(1.0));
  deformed.vertexRotations = rotations;
  CHECK(ahead.plan(indices, deformed, cache, requests) == 0);

  // A cache that holds just one frame: the frame's own textures keep their slots, nothing is decoded ahead.
  engine::TextureCache tight(10 * 9);
  engine::DecodePrefetch squeezed;
  for (int f = 0; f < 20; ++f) {
    const engine::FrameConditions c = orbitConditions(2.0 * f);
    engine::FramePlan plan = engine::planFrame(indices, c, tight);
    const size_t own = plan.requests.size();
    CHECK_NOTHROW(squeezed.plan(indices, c, tight, plan.requests));
    CHECK(plan.requests.size() - own <= size_t(10 * 9) - plan.texturesUsed);
  }
}
