#include "scene/scene_v1.h"

#include <cmath>

namespace btfx::scene {

engine::Camera calibratedCamera(const JsonField& f, bool withSize) {
  const JsonField kField = f["K"];
  const std::vector<double> k = kField.numbers(9);
  if (k[1] != 0 || k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1 || k[0] <= 0 || k[4] <= 0)
    kField.fail("expected [fx,0,cx, 0,fy,cy, 0,0,1] with fx, fy > 0");
  for (size_t i : {0, 4})
    if (k[i] > 1e7) kField[i].fail("a focal length in (0, 1e7] pixels expected");
  for (size_t i : {2, 5})
    if (std::abs(k[i]) > 1e7) kField[i].fail("a principal point within 1e7 pixels expected");
  const JsonField wField = f["world_to_camera"];
  const std::vector<double> m = wField.numbers(16);
  glm::dmat4 w(1.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) w[c][r] = m[size_t(r * 4 + c)]; // row-major in the file, glm is column-major
  const glm::dmat3 rot(w);
  const glm::dmat3 should = glm::transpose(rot) * rot;
  double off = std::abs(m[12]) + std::abs(m[13]) + std::abs(m[14]) + std::abs(m[15] - 1);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) off += std::abs(should[c][r] - (r == c ? 1.0 : 0.0));
  if (off > 1e-4 || glm::determinant(rot) < 0) wField.fail("expected a rigid transform (rotation and translation)");
  for (size_t i : {3, 7, 11})
    if (std::abs(m[i]) > 1e6) wField[i].fail("a translation within 1e6 expected");
  engine::Camera camera;
  camera.fx = k[0], camera.cx = k[2], camera.fy = k[4], camera.cy = k[5];
  camera.worldToCamera = w;
  if (withSize) {
    const JsonField size = f["image_size"];
    if (size.size() != 2) size.fail("expected [width, height]");
    camera.width = int(size[0].integer(1, 16384));
    camera.height = int(size[1].integer(1, 16384));
  }
  return camera;
}

Scene readVersion1(const JsonField& root, const std::filesystem::path& path) {
  root.expectKeys({"version", "camera", "turntable_deg", "light", "model", "background", "view_elevation_start_deg",
                   "light_elevation_start_deg", "twist_deg_per_unit", "deformed_mesh"});
  Scene s;
  s.version = 1;
  s.file = path;
  const JsonField cameraField = root["camera"];
  cameraField.expectKeys({"K", "world_to_camera", "image_size"});
  CameraDesc camera;
  camera.name = "camera";
  camera.kind = CameraDesc::Kind::Calibrated;
  camera.calibrated = calibratedCamera(cameraField, true);
  s.width = camera.calibrated.width;
  s.height = camera.calibrated.height;
  s.cameras.push_back(camera);

  root["light"].expectKeys({"direction"});
  const JsonField direction = root["light"]["direction"];
  const std::vector<double> l = direction.numbers(3);
  const glm::dvec3 d(l[0], l[1], l[2]);
  if (std::abs(glm::length(d) - 1.0) > 1e-3) direction.fail("expected a unit vector");
  LightDesc light;
  light.direction = d;
  light.shadows = false; // one object, its own shadows in its textures
  s.lights.push_back(light);

  BtfObjectDesc o;
  o.name = "model";
  // Optional in version 1: `btfx render --model` names it (and bench fidelity reads truth views).
  if (root.has("model")) o.model = path.parent_path() / root["model"].string();
  if (root.has("turntable_deg")) o.turntableDeg = root["turntable_deg"].number(-1e6, 1e6);
  for (const char* key : {"view_elevation_start_deg", "light_elevation_start_deg"})
    if (root.has(key)) (key[0] == 'v' ? o.viewElevationStart : o.lightElevationStart) = root[key].number(-90, 90);
  if (root.has("twist_deg_per_unit")) o.twistDegPerUnit = root["twist_deg_per_unit"].number(-3600, 3600);
  if (root.has("deformed_mesh")) {
    if (root.has("twist_deg_per_unit")) root["deformed_mesh"].fail("give either twist_deg_per_unit or deformed_mesh, not both");
    o.deformedMesh = path.parent_path() / root["deformed_mesh"].string();
  }
  s.objects.push_back(o);
  if (root.has("background")) {
    const JsonField field = root["background"];
    const std::vector<double> b = field.numbers(field.size() == 4 ? 4 : 3);
    s.background = {float(b[0]), float(b[1]), float(b[2]), b.size() == 4 ? float(b[3]) : 1.0f};
  }
  s.ambient = glm::dvec3(0.0);
  return s;
}

} // namespace btfx::scene
