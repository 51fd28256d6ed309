// Textured CG materials (scene "material": {"base_color_texture": ...}, engine/vk/texture.h): a plane seen
// from straight above under ambient light only shows its 2 x 2 texture, each texel in its quadrant, in the
// texture's own colours (the sRGB file decoded to linear, times the base colour and the ambient light);
// a texture with a NaN pixel is an input error naming the file.
#include <doctest/doctest.h>

#include <fstream>

#include <algorithm>
#include <limits>

#include "image/image_data.h"
#include "scene/mesh_assets.h"
#include "scene/scene_renderer.h"
#include "support/gpu_fixture.h"
#include "support/test_data.h"

using namespace btfx;
namespace fs = std::filesystem;

TEST_CASE("a textured plane shows each texel of its texture in its quadrant") {
  const fs::path dir = test::freshDir("scene_texture");
  image::ImageData texture(2, 2); // top row (v = 0, toward -z): red, green; bottom row: blue, white
  const float colours[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (int i = 0; i < 4; ++i) {
    float* p = texture.pixel(i % 2, i / 2);
    p[0] = colours[i][0], p[1] = colours[i][1], p[2] = colours[i][2], p[3] = 1.0f;
  }
  image::writeImage(dir / "quadrants.png", texture);
  std::ofstream(dir / "scene.json") << R"({"version": 2, "image_size": [200, 200], "background": [0, 0, 0], "ambient": [1, 1, 1],
    "cameras": [{"look_at": {"eye": [0, 4, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov_y_deg": 40}}],
    "lights": [{"direction": [0, -1, 0]}],
    "meshes": [{"name": "floor", "primitive": {"plane": [2, 2]},
                "material": {"base_color": [0.5, 0.5, 0.5], "base_color_texture": "quadrants.png", "roughness": 1}}]})";
  test::GpuFixture gpu;
  const scene::Scene s = scene::readScene(dir / "scene.json");
  scene::SceneRenderer renderer(gpu.device(), s, {});
  const image::ImageData image = renderer.render(0);
  const engine::Camera camera = s.cameras[0].at(0, s.width, s.height);
  for (int i = 0; i < 4; ++i) {
    // The plane's u runs along +x and v along +z, over [-1, 1]: texel centres at +-0.5.
    const glm::dvec3 centre(i % 2 == 0 ? -0.5 : 0.5, 0.0, i / 2 == 0 ? -0.5 : 0.5);
    const glm::dvec2 p = camera.project(centre);
    const float* rgba = image.pixel(int(std::lround(p.x)), int(std::lround(p.y)));
    CAPTURE(i);
    for (int c = 0; c < 3; ++c) CHECK(rgba[c] == doctest::Approx(0.5 * colours[i][c]).epsilon(0.02));
  }
}

TEST_CASE("a texture with a pixel that is not finite is an input error naming the file") {
  const fs::path dir = test::freshDir("scene_texture_nan");
  image::ImageData texture(2, 2);
  std::fill(texture.rgba.begin(), texture.rgba.end(), 0.5f);
  texture.pixel(1, 1)[1] = std::numeric_limits<float>::quiet_NaN();
  image::writeImage(dir / "nan.exr", texture);
  scene::MeshObjectDesc desc;
  desc.primitive = scene::MeshObjectDesc::Primitive::Plane;
  desc.material.baseColorTexture = dir / "nan.exr";
  try {
    (void)scene::loadMesh(desc);
    FAIL("a NaN texture was read");
  } catch (const Failure& f) {
    CHECK(f.error().kind == ErrorKind::Input);
    CHECK(f.error().file == (dir / "nan.exr").string());
    CHECK(f.error().field == "pixels");
  }
}
