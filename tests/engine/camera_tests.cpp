#include <doctest/doctest.h>

#include "engine/render/camera.h"

using namespace btfx;

TEST_CASE("a look-at camera follows the OpenCV convention") {
  const engine::Camera cam = engine::lookAtCamera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 60.0, 640, 480);
  SUBCASE("the target projects to the principal point, up is image -y, world +x is image +x from the front") {
    const glm::dvec2 c = cam.project({0, 0, 0});
    CHECK(c.x == doctest::Approx(319.5));
    CHECK(c.y == doctest::Approx(239.5));
    CHECK(cam.project({0, 1, 0}).y < c.y);
    CHECK(cam.project({1, 0, 0}).x > c.x); // looking down -z with y up, world +x is to the right
  }
  SUBCASE("the camera centre is recovered from world_to_camera") {
    const glm::dvec3 p = cam.position();
    CHECK(p.x == doctest::Approx(0.0));
    CHECK(p.z == doctest::Approx(5.0));
  }
  SUBCASE("clip space agrees with the pixel projection at pixel centres") {
    const glm::dvec3 world(0.4, -0.3, 0.7);
    const glm::vec4 clip = cam.viewProjection() * glm::vec4(glm::vec3(world), 1.0f);
    const double fbx = (clip.x / clip.w + 1.0) * 0.5 * cam.width;  // framebuffer coordinate
    const double fby = (clip.y / clip.w + 1.0) * 0.5 * cam.height; // pixel centre at +0.5
    const glm::dvec2 px = cam.project(world);
    CHECK(fbx - 0.5 == doctest::Approx(px.x).epsilon(1e-5));
    CHECK(fby - 0.5 == doctest::Approx(px.y).epsilon(1e-5));
    CHECK(clip.z / clip.w > 0.0f);
    CHECK(clip.z / clip.w < 1.0f);
  }
}
