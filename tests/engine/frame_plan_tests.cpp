#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "base/error.h"
#include "engine/render/frame_plan.h"
#include "engine/render/visibility.h"

using namespace btfx;

namespace {

glm::dvec3 direction(double azimuthDeg, double elevationDeg) {
  const double a = azimuthDeg * std::numbers::pi / 180, e = elevationDeg * std::numbers::pi / 180;
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

engine::FrameConditions paperConditions(double viewAz, double viewEl, double lightAz, double lightEl) {
  engine::FrameConditions c;
  c.views = {12, 30, 3, 0, 30};
  c.lights = {12, 30, 6, -60, 30};
  c.toCamera = direction(viewAz, viewEl);
  c.toLight = direction(lightAz, lightEl);
  return c;
}

const std::vector<uint32_t> kTwoTriangles = {0, 1, 2, 2, 1, 3};

float weightSum(const engine::VertexSamples& s) {
  float sum = 0;
  for (float w : s.weight) sum += w;
  return sum;
}

} // namespace

TEST_CASE("a frame asks for each polygon's nine textures once, and a still camera for none") {
  engine::TextureCache cache(64);
  const engine::FrameConditions c = paperConditions(40, 10, 100, 5); // strictly inside lattice cells
  const engine::FramePlan first = engine::planFrame(kTwoTriangles, c, cache);
  CHECK(first.requests.size() == 2 * 9);
  CHECK(first.texturesUsed == 2 * 9);
  for (const auto& s : first.samples) CHECK(weightSum(s) == doctest::Approx(1.0f));
  std::set<std::tuple<uint32_t, uint32_t, uint32_t>> distinct;
  for (const auto& r : first.requests) {
    CHECK(r.view < 36);
    CHECK(r.light < 72);
    distinct.insert({r.polygon, r.view, r.light});
  }
  CHECK(distinct.size() == first.requests.size());

  const engine::FramePlan again = engine::planFrame(kTwoTriangles, c, cache);
  CHECK(again.requests.empty());
  // A move within the same lattice cells changes weights, not textures.
  const engine::FramePlan moved = engine::planFrame(kTwoTriangles, paperConditions(44, 12, 103, 7), cache);
  CHECK(moved.requests.empty());
  CHECK(moved.samples[0].weight != first.samples[0].weight);
}

TEST_CASE("on a lattice point a vertex uses one texture; missing samples drop out and the rest renormalise") {
  engine::TextureCache cache(64);
  engine::FrameConditions c = paperConditions(60, 30, 90, 0);
  const engine::FramePlan exact = engine::planFrame(kTwoTriangles, c, cache);
  CHECK(exact.texturesUsed == 2);
  CHECK(exact.requests.size() == 2);

  engine::TextureCache cache2(64);
  c = paperConditions(40, 10, 100, 5);
  uint32_t dropped = 0;
  c.present = [&](uint32_t polygon, uint32_t view, uint32_t light) {
    const bool missing = polygon == 0 && (view + light) % 2 == 0;
    return !missing;
  };
  const engine::FramePlan partial = engine::planFrame(kTwoTriangles, c, cache2);
  for (size_t corner = 0; corner < 3; ++corner) {
    CHECK(weightSum(partial.samples[corner]) == doctest::Approx(1.0f));
    for (float w : partial.samples[corner].weight) dropped += w == 0.0f;
  }
  CHECK(dropped > 0);
  for (const auto& r : partial.requests) CHECK_FALSE((r.polygon == 0 && (r.view + r.light) % 2 == 0));

  engine::TextureCache cache3(64);
  c.present = [](uint32_t, uint32_t, uint32_t) { return false; };
  const engine::FramePlan none = engine::planFrame(kTwoTriangles, c, cache3);
  CHECK(none.requests.empty());
  for (const auto& s : none.samples) CHECK(weightSum(s) == 0.0f);
}

TEST_CASE("a per-vertex rotation turns the lookup directions back to the undeformed surface") {
  engine::TextureCache cache(128);
  engine::FrameConditions c = paperConditions(60, 30, 90, 0);
  // Vertex 3 is turned by 30 degrees about +y: looking from azimuth 60 it sees what azimuth 30 saw.
  std::vector<glm::dmat3> rotations(4, glm::dmat3(1.0));
  rotations[3] = glm::dmat3(glm::rotate(glm::dmat4(1.0), std::numbers::pi / 6, glm::dvec3(0, 1, 0)));
  c.vertexRotations = rotations;
  const engine::FramePlan plan = engine::planFrame(kTwoTriangles, c, cache);
  // Triangle 1's corner 2 is vertex 3: its single texture has view azimuth index 1 (30 degrees),
  // elevation index 1, and light azimuth index 2 (60 degrees), elevation index 2 (0 degrees).
  const engine::VertexSamples& s = plan.samples[1 * 3 + 2];
  int nonzero = 0;
  for (float w : s.weight) nonzero += w > 0;
  CHECK(nonzero == 1);
  bool found = false;
  for (const auto& r : plan.requests)
    if (r.polygon == 1 && r.view == 1 * 3 + 1 && r.light == 2 * 6 + 2) found = true;
  CHECK(found);
}

TEST_CASE("the texture cache reuses the least recently used slots and refuses an oversized frame") {
  engine::TextureCache cache(18);
  const engine::FramePlan a = engine::planFrame(kTwoTriangles, paperConditions(40, 10, 100, 5), cache);
  CHECK(a.requests.size() == 18);
  // A different cell: 18 new textures, each evicting one of the previous frame's.
  const engine::FramePlan b = engine::planFrame(kTwoTriangles, paperConditions(190, 40, 250, 40), cache);
  CHECK(b.requests.size() == 18);
  std::set<uint32_t> slots;
  for (const auto& r : b.requests) slots.insert(r.slot);
  CHECK(slots.size() == 18);
  engine::TextureCache small(10);
  CHECK_THROWS_WITH_AS(engine::planFrame(kTwoTriangles, paperConditions(40, 10, 100, 5), small),
                       doctest::Contains("more than the texture cache"), Failure);
}

TEST_CASE("the texture cache evicts in order of last use: a texture used again outlives older ones") {
  engine::TextureCache cache(3);
  bool fresh = false;
  cache.beginFrame();
  const uint32_t a = cache.slotFor(0, 1, 1, fresh), b = cache.slotFor(0, 2, 2, fresh), c = cache.slotFor(0, 3, 3, fresh);
  CHECK(std::set<uint32_t>{a, b, c}.size() == 3);
  cache.beginFrame();
  CHECK(cache.slotFor(0, 1, 1, fresh) == a); // a is now the most recent
  CHECK_FALSE(fresh);
  CHECK(cache.slotFor(1, 0, 0, fresh) == b); // b, the least recent, goes
  CHECK(fresh);
  cache.beginFrame();
  CHECK(cache.slotFor(0, 2, 2, fresh) == c); // b again: decoded anew, into c's slot (c is now the oldest)
  CHECK(fresh);
  CHECK(cache.slotFor(0, 1, 1, fresh) == a);
  CHECK_FALSE(fresh);
  CHECK(cache.resident() == 3);
  CHECK(cache.slotFor(2, 0, 0, fresh) == b); // the last slot not used in this frame
  CHECK_THROWS_WITH_AS(cache.slotFor(3, 0, 0, fresh), doctest::Contains("more than the texture cache"), Failure);
  cache.discard(b); // emptied: the next new texture takes it, and (2, 0, 0) is no longer cached
  CHECK(cache.resident() == 2);
  cache.beginFrame();
  CHECK(cache.slotFor(4, 0, 0, fresh) == b);
  CHECK(fresh);
}

TEST_CASE("a frame too big for the cache leaves no texture marked cached that was never decoded") {
  engine::TextureCache small(10);
  CHECK_THROWS_AS(engine::planFrame(kTwoTriangles, paperConditions(40, 10, 100, 5), small), Failure);
  CHECK(small.resident() == 0);
  engine::TextureCache enough(18);
  const engine::FramePlan plan = engine::planFrame(kTwoTriangles, paperConditions(40, 10, 100, 5), enough);
  CHECK(plan.requests.size() == 18); // every texture requested, none assumed decoded
}

TEST_CASE("only triangles the camera can show are sampled: back faces and those outside the view volume get nothing") {
  // Four triangles in the z = 0 plane seen from +z: 0 faces the camera, 1 is the same triangle wound the
  // other way (a back face), 2 faces the camera but lies far off to the side, 3 faces it on the far side.
  const std::vector<float> positions = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0, 0.5f, 0,          // 0 1 2
                                        100.5f, -0.5f, 0, 101.5f, -0.5f, 0, 101, 0.5f, 0}; // 3 4 5
  const std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 1, 3, 4, 5, 2, 1, 0};
  const glm::dvec3 eye(0, 0, 3);
  const glm::mat4 view = glm::lookAt(glm::vec3(eye), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 projection = glm::perspective(glm::radians(40.0f), 1.0f, 0.1f, 10.0f);
  const std::vector<uint8_t> visible = engine::visibleTriangles(indices, positions, eye, projection * view);
  CHECK(visible == std::vector<uint8_t>{1, 0, 0, 0});

  engine::FrameConditions c = paperConditions(40, 10, 100, 5);
  c.visible = visible;
  engine::TextureCache cache(64);
  const engine::FramePlan plan = engine::planFrame(indices, c, cache);
  CHECK(plan.requests.size() == 9);
  for (const auto& r : plan.requests) CHECK(r.polygon == 0);
  CHECK(weightSum(plan.samples[3]) == 0.0f);
}

TEST_CASE("a vertex whose nine samples are all missing takes the nearest captured texture, not black") {
  engine::FrameConditions c = paperConditions(40, 10, 100, 5); // views near azimuth 30..60, lights near 90..120
  // Only one texture of polygon 0 exists nearby: view (azimuth 60, elevation 0), light (azimuth 150, elevation 0);
  // a farther one (view azimuth 180) exists too and must lose.
  const uint32_t nearView = 2 * 3 + 0, nearLight = 5 * 6 + 2, farView = 6 * 3 + 0;
  c.present = [&](uint32_t polygon, uint32_t view, uint32_t light) {
    return polygon != 0 || (light == nearLight && (view == nearView || view == farView));
  };
  engine::TextureCache cache(64);
  const engine::FramePlan plan = engine::planFrame(kTwoTriangles, c, cache);
  const engine::VertexSamples& s = plan.samples[0];
  CHECK(weightSum(s) == doctest::Approx(1.0f));
  CHECK(s.weight[0] == 1.0f);
  CHECK(s.view[0] == nearView);
  CHECK(s.light[0] == nearLight);
  // Polygon 1 has everything: its usual nine.
  CHECK(weightSum(plan.samples[3]) == doctest::Approx(1.0f));
  CHECK(plan.requests.size() == 1 + 9);
}
