#include "engine/render/scene.h"

#include <cmath>

#include "base/json.h"

namespace btfx::engine {

Scene readScene(const std::filesystem::path& path) {
  const nlohmann::json doc = readJsonFile(path);
  const JsonField root(doc, path.string());
  Scene scene;
  const JsonField camera = root["camera"];
  const std::vector<double> k = camera["K"].numbers(9);
  if (k[1] != 0 || k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1 || k[0] <= 0 || k[4] <= 0)
    camera["K"].fail("expected [fx,0,cx, 0,fy,cy, 0,0,1] with fx, fy > 0");
  const std::vector<double> m = camera["world_to_camera"].numbers(16);
  glm::dmat4 w(1.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) w[c][r] = m[size_t(r * 4 + c)]; // row-major in the file, glm is column-major
  const glm::dmat3 rot(w);
  const glm::dmat3 should = glm::transpose(rot) * rot;
  double off = std::abs(m[12]) + std::abs(m[13]) + std::abs(m[14]) + std::abs(m[15] - 1);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) off += std::abs(should[c][r] - (r == c ? 1.0 : 0.0));
  if (off > 1e-4 || glm::determinant(rot) < 0) camera["world_to_camera"].fail("expected a rigid transform (rotation and translation)");
  const JsonField size = camera["image_size"];
  scene.view.camera.width = int(size[0].integer(1, 16384));
  scene.view.camera.height = int(size[1].integer(1, 16384));
  scene.view.camera.fx = k[0], scene.view.camera.cx = k[2], scene.view.camera.fy = k[4], scene.view.camera.cy = k[5];
  scene.view.camera.worldToCamera = w;

  if (root.has("turntable_deg")) scene.view.turntableDegrees = root["turntable_deg"].number();
  const std::vector<double> l = root["light"]["direction"].numbers(3);
  const glm::dvec3 light(l[0], l[1], l[2]);
  if (std::abs(glm::length(light) - 1.0) > 1e-3) root["light"]["direction"].fail("expected a unit vector");
  scene.view.lightDirection = light;
  // Model files record where their lattice elevations start; a scene may override them.
  for (const char* key : {"view_elevation_start_deg", "light_elevation_start_deg"})
    if (root.has(key)) {
      const double v = root[key].number();
      if (v < -90 || v > 90) root[key].fail("expected an elevation in [-90, 90] degrees, got " + std::to_string(v));
      (key[0] == 'v' ? scene.view.viewElevationStart : scene.view.lightElevationStart) = v;
    }
  if (root.has("background")) {
    // [r, g, b] linear, opaque; or [r, g, b, a] (a = 0: transparent, for compositing and `btfx diff --covered`).
    const JsonField field = root["background"];
    const std::vector<double> b = field.numbers(field.size() == 4 ? 4 : 3);
    scene.view.background = {float(b[0]), float(b[1]), float(b[2]), b.size() == 4 ? float(b[3]) : 1.0f};
  }
  if (root.has("twist_deg_per_unit")) scene.twistDegreesPerUnit = root["twist_deg_per_unit"].number();
  if (root.has("deformed_mesh")) scene.deformedMesh = path.parent_path() / root["deformed_mesh"].string();
  if (root.has("twist_deg_per_unit") && root.has("deformed_mesh"))
    root["deformed_mesh"].fail("give either twist_deg_per_unit or deformed_mesh, not both");
  if (root.has("model")) scene.model = path.parent_path() / root["model"].string();
  return scene;
}

} // namespace btfx::engine
