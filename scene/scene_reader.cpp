// readScene: scene files version 2 (scenes/README.md), every key checked; version 1 in scene_v1.cpp.
#include <cmath>
#include <set>

#include "base/json.h"
#include "image/image_data.h"
#include "scene/gltf_mesh.h"
#include "scene/scene.h"
#include "scene/scene_v1.h"

namespace btfx::scene {
namespace {

// Bounds on what a scene may say: finite numbers far beyond any real scene are refused rather than
// drawn as an empty frame.
constexpr double kMaxCoordinate = 1e6;  // world units (translations, eyes, targets, radii)
constexpr double kMaxAngle = 1e6;       // degrees (keys of a turning turntable may pass 360)
constexpr double kMaxTime = 1e6;        // seconds
constexpr double kMaxRadiance = 1e6;

glm::dvec3 vec3(const JsonField& f, double lo, double hi) {
  if (!f.isArray() || f.size() != 3) f.fail("expected an array of 3 numbers");
  return {f[0].number(lo, hi), f[1].number(lo, hi), f[2].number(lo, hi)};
}

// A value or {"keys": [[t, value], ...]}: times in [0, kMaxTime], strictly increasing.
template <typename T, typename ReadValue>
Track<T> track(const JsonField& f, ReadValue readValue) {
  if (!f.isObject()) return Track<T>(readValue(f));
  f.expectKeys({"keys"});
  const JsonField keys = f["keys"];
  if (keys.size() == 0) keys.fail("expected at least one key [time_s, value]");
  Track<T> out;
  for (size_t i = 0; i < keys.size(); ++i) {
    const JsonField key = keys[i];
    if (key.size() != 2) key.fail("expected [time_s, value]");
    const double t = key[0].number(0, kMaxTime);
    if (!out.keys.empty() && t <= out.keys.back().first) key[0].fail("key times must increase");
    out.keys.emplace_back(t, readValue(key[1]));
  }
  return out;
}

Track<double> scalar(const JsonField& f, double lo, double hi) {
  return track<double>(f, [&](const JsonField& v) { return v.number(lo, hi); });
}
Track<glm::dvec3> vector3(const JsonField& f, double lo, double hi) {
  return track<glm::dvec3>(f, [&](const JsonField& v) { return vec3(v, lo, hi); });
}

std::string name(const JsonField& f, std::set<std::string>& taken, const std::string& fallback) {
  if (!f.has("name")) return fallback;
  const std::string n = f["name"].string();
  if (n.empty()) f["name"].fail("expected a non-empty name");
  if (!taken.insert(n).second) f["name"].fail("name \"" + n + "\" given to two entries");
  return n;
}

CameraDesc camera(const JsonField& f, std::set<std::string>& names, size_t index) {
  CameraDesc c;
  c.name = name(f, names, "camera" + std::to_string(index));
  const int forms = int(f.has("look_at")) + int(f.has("orbit")) + int(f.has("K"));
  if (forms != 1) f.fail("expected exactly one of \"look_at\", \"orbit\" or \"K\" (with \"world_to_camera\")");
  const auto fov = [&](const JsonField& g) {
    if (g.has("fov_y_deg")) c.fovYDeg = scalar(g["fov_y_deg"], 0.1, 179.0);
  };
  if (f.has("look_at")) {
    f.expectKeys({"name", "look_at"});
    const JsonField g = f["look_at"];
    g.expectKeys({"eye", "target", "up", "fov_y_deg"});
    c.kind = CameraDesc::Kind::LookAt;
    c.eye = vector3(g["eye"], -kMaxCoordinate, kMaxCoordinate);
    c.target = vector3(g["target"], -kMaxCoordinate, kMaxCoordinate);
    if (g.has("up")) c.up = vec3(g["up"], -1e3, 1e3);
    if (glm::length(c.up) < 1e-9) g["up"].fail("expected a non-zero vector");
    fov(g);
    if (!c.eye.animated() && !c.target.animated()) {
      const glm::dvec3 d = c.target.at(0) - c.eye.at(0);
      if (glm::length(d) < 1e-9) g["target"].fail("the target is at the eye");
      if (glm::length(glm::cross(glm::normalize(d), glm::normalize(c.up))) < 1e-6) g["up"].fail("\"up\" is along the line of sight");
    }
  } else if (f.has("orbit")) {
    f.expectKeys({"name", "orbit"});
    const JsonField g = f["orbit"];
    g.expectKeys({"target", "radius", "elevation_deg", "azimuth_deg", "fov_y_deg"});
    c.kind = CameraDesc::Kind::Orbit;
    c.target = g.has("target") ? vector3(g["target"], -kMaxCoordinate, kMaxCoordinate) : Track<glm::dvec3>(glm::dvec3(0.0));
    c.radius = scalar(g["radius"], 1e-6, kMaxCoordinate);
    if (g.has("elevation_deg")) c.elevationDeg = scalar(g["elevation_deg"], -89.9, 89.9);
    if (g.has("azimuth_deg")) c.azimuthDeg = scalar(g["azimuth_deg"], -kMaxAngle, kMaxAngle);
    fov(g);
  } else {
    f.expectKeys({"name", "K", "world_to_camera"});
    c.kind = CameraDesc::Kind::Calibrated;
    c.calibrated = calibratedCamera(f);
  }
  return c;
}

LightDesc light(const JsonField& f) {
  f.expectKeys({"direction", "azimuth_deg", "elevation_deg", "color", "intensity", "shadows", "shadow_strength"});
  LightDesc l;
  if (f.has("direction")) {
    if (f.has("azimuth_deg") || f.has("elevation_deg")) f.fail("give \"direction\" or \"azimuth_deg\"/\"elevation_deg\", not both");
    l.direction = vector3(f["direction"], -1e3, 1e3);
    for (const auto& [t, d] : l.direction.keys)
      if (glm::length(d) < 1e-9) f["direction"].fail("expected a non-zero vector (toward the light)");
  } else if (f.has("azimuth_deg") || f.has("elevation_deg")) {
    // Sampled at the union of both tracks' key times, the direction follows the angles between keys
    // only approximately (linear in the vector): give keys no more than ~30 degrees apart.
    const Track<double> az = f.has("azimuth_deg") ? scalar(f["azimuth_deg"], -kMaxAngle, kMaxAngle) : Track<double>(0.0);
    const Track<double> el = f.has("elevation_deg") ? scalar(f["elevation_deg"], -90, 90) : Track<double>(45.0);
    std::set<double> times;
    for (const auto& k : az.keys) times.insert(k.first);
    for (const auto& k : el.keys) times.insert(k.first);
    l.direction.keys.clear();
    for (double t : times) l.direction.keys.emplace_back(t, directionFromAngles(az.at(t), el.at(t)));
  } else {
    f.fail("expected \"direction\" or \"azimuth_deg\"/\"elevation_deg\"");
  }
  if (f.has("color")) l.color = vec3(f["color"], 0, kMaxRadiance);
  if (f.has("intensity")) l.intensity = scalar(f["intensity"], 0, kMaxRadiance);
  if (f.has("shadows")) l.shadows = f["shadows"].boolean();
  if (f.has("shadow_strength")) l.shadowStrength = f["shadow_strength"].number(0, 1);
  return l;
}

TransformDesc transform(const JsonField& f) {
  TransformDesc t;
  if (f.has("translation")) t.translation = vector3(f["translation"], -kMaxCoordinate, kMaxCoordinate);
  if (f.has("rotation_deg")) t.rotationDeg = vector3(f["rotation_deg"], -kMaxAngle, kMaxAngle);
  if (f.has("scale")) t.scale = scalar(f["scale"], 1e-6, 1e6);
  return t;
}

std::filesystem::path file(const JsonField& f, const std::filesystem::path& sceneFile) {
  const std::string s = f.string();
  if (s.empty()) f.fail("expected a file name");
  const std::filesystem::path p = sceneFile.parent_path() / s;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) f.fail("no such file: " + p.string());
  return p;
}

BtfObjectDesc btfObject(const JsonField& f, const std::filesystem::path& sceneFile, std::set<std::string>& names, size_t index) {
  f.expectKeys({"name", "model", "database", "translation", "rotation_deg", "scale", "turntable_deg", "squash", "bend_deg_per_unit",
                "twist_deg_per_unit", "deformed_mesh", "view_elevation_start_deg", "light_elevation_start_deg"});
  BtfObjectDesc o;
  o.name = name(f, names, "object" + std::to_string(index));
  if (f.has("model") == f.has("database")) f.fail("expected exactly one of \"model\" (compressed) or \"database\" (raw)");
  if (f.has("model")) {
    const JsonField m = f["model"];
    if (m.isArray()) {
      if (m.size() == 0) m.fail("expected a file name or a non-empty list of file names");
      for (size_t i = 0; i < m.size(); ++i) o.models.push_back(file(m[i], sceneFile));
    } else {
      o.models.push_back(file(m, sceneFile));
    }
    o.model = o.models.front();
  } else {
    o.database = file(f["database"], sceneFile);
  }
  o.transform = transform(f);
  if (f.has("turntable_deg")) o.turntableDeg = scalar(f["turntable_deg"], -kMaxAngle, kMaxAngle);
  if (f.has("squash")) o.squash = scalar(f["squash"], -0.9, 0.9);
  if (f.has("bend_deg_per_unit")) o.bendDegPerUnit = scalar(f["bend_deg_per_unit"], -3600, 3600);
  if (f.has("twist_deg_per_unit")) o.twistDegPerUnit = scalar(f["twist_deg_per_unit"], -3600, 3600);
  if (f.has("deformed_mesh")) {
    for (const char* key : {"squash", "bend_deg_per_unit", "twist_deg_per_unit"})
      if (f.has(key)) f["deformed_mesh"].fail(std::string("give either ") + key + " or deformed_mesh, not both");
    o.deformedMesh = file(f["deformed_mesh"], sceneFile);
  }
  if (f.has("view_elevation_start_deg")) o.viewElevationStart = f["view_elevation_start_deg"].number(-90, 90);
  if (f.has("light_elevation_start_deg")) o.lightElevationStart = f["light_elevation_start_deg"].number(-90, 90);
  return o;
}

MeshObjectDesc meshObject(const JsonField& f, const std::filesystem::path& sceneFile, std::set<std::string>& names, size_t index) {
  f.expectKeys({"name", "file", "primitive", "translation", "rotation_deg", "scale", "material"});
  MeshObjectDesc m;
  m.name = name(f, names, "mesh" + std::to_string(index));
  if (f.has("file") == f.has("primitive")) f.fail("expected exactly one of \"file\" or \"primitive\"");
  if (f.has("file")) {
    m.file = file(f["file"], sceneFile);
  } else {
    const JsonField p = f["primitive"];
    p.expectKeys({"plane", "box", "sphere", "torus"});
    if (p.json().size() != 1) p.fail("expected one of \"plane\": [x, z], \"box\": [x, y, z], \"sphere\": r, \"torus\": [R, r]");
    const double lo = 1e-6, hi = kMaxCoordinate;
    if (p.has("plane")) {
      m.primitive = MeshObjectDesc::Primitive::Plane;
      if (p["plane"].size() != 2) p["plane"].fail("expected [size_x, size_z]");
      m.size = {p["plane"][0].number(lo, hi), 0.0, p["plane"][1].number(lo, hi)};
    } else if (p.has("box")) {
      m.primitive = MeshObjectDesc::Primitive::Box;
      m.size = vec3(p["box"], lo, hi);
    } else if (p.has("sphere")) {
      m.primitive = MeshObjectDesc::Primitive::Sphere;
      m.size = glm::dvec3(p["sphere"].number(lo, hi));
    } else {
      m.primitive = MeshObjectDesc::Primitive::Torus;
      if (p["torus"].size() != 2) p["torus"].fail("expected [major_radius, minor_radius]");
      m.size = {p["torus"][0].number(lo, hi), p["torus"][1].number(lo, hi), 0.0};
    }
  }
  m.transform = transform(f);
  if (f.has("material")) {
    const JsonField g = f["material"];
    g.expectKeys({"base_color", "base_color_texture", "roughness", "metallic"});
    m.materialGiven = true;
    if (g.has("base_color")) m.material.baseColor = vec3(g["base_color"], 0, 1);
    if (g.has("base_color_texture")) {
      const std::filesystem::path texture = file(g["base_color_texture"], sceneFile);
      const std::string extension = image::lowerExtension(texture);
      if (extension != ".png" && extension != ".exr") g["base_color_texture"].fail("expected a .png or .exr image");
      if (m.primitive == MeshObjectDesc::Primitive::None && !isGltfFile(m.file))
        g["base_color_texture"].fail("a texture needs texture coordinates, which btfx reads from glTF files and makes for primitives, not from " +
                                     m.file.extension().string() + " files");
      m.material.baseColorTexture = texture;
    }
    if (g.has("roughness")) m.material.roughness = g["roughness"].number(0, 1);
    if (g.has("metallic")) m.material.metallic = g["metallic"].number(0, 1);
  }
  return m;
}

std::array<float, 4> background(const JsonField& f) {
  if (!f.isArray() || (f.size() != 3 && f.size() != 4)) f.fail("expected [r, g, b] or [r, g, b, a] (linear)");
  const std::vector<double> b = f.numbers(f.size());
  for (size_t i = 0; i < b.size(); ++i)
    if (b[i] < 0 || b[i] > (i == 3 ? 1.0 : kMaxRadiance)) f[i].fail("expected a value in [0, " + std::string(i == 3 ? "1" : "1e6") + "]");
  return {float(b[0]), float(b[1]), float(b[2]), b.size() == 4 ? float(b[3]) : 1.0f};
}

Scene readVersion2(const JsonField& root, const std::filesystem::path& path) {
  root.expectKeys({"version", "image_size", "background", "background_image", "ambient", "shadow_map_size", "cameras", "lights", "objects", "meshes",
                   "animation"});
  Scene s;
  s.file = path;
  if (root.has("image_size")) {
    if (root["image_size"].size() != 2) root["image_size"].fail("expected [width, height]");
    s.width = int(root["image_size"][0].integer(1, 16384));
    s.height = int(root["image_size"][1].integer(1, 16384));
  }
  if (root.has("background")) s.background = background(root["background"]);
  if (root.has("background_image")) s.backgroundImage = file(root["background_image"], path);
  if (root.has("ambient")) s.ambient = vec3(root["ambient"], 0, kMaxRadiance);
  if (root.has("shadow_map_size")) s.shadowMapSize = int(root["shadow_map_size"].integer(16, 8192));
  std::set<std::string> cameraNames, objectNames;
  const JsonField cameras = root["cameras"];
  if (cameras.size() == 0) cameras.fail("expected at least one camera");
  for (size_t i = 0; i < cameras.size(); ++i) s.cameras.push_back(camera(cameras[i], cameraNames, i));
  if (root.has("lights"))
    for (size_t i = 0; i < root["lights"].size(); ++i) s.lights.push_back(light(root["lights"][i]));
  if (root.has("objects"))
    for (size_t i = 0; i < root["objects"].size(); ++i) s.objects.push_back(btfObject(root["objects"][i], path, objectNames, i));
  if (root.has("meshes"))
    for (size_t i = 0; i < root["meshes"].size(); ++i) s.meshes.push_back(meshObject(root["meshes"][i], path, objectNames, i));
  if (s.objects.empty() && s.meshes.empty()) root.fail("the scene draws nothing: expected \"objects\" or \"meshes\"");
  if (root.has("animation")) {
    const JsonField a = root["animation"];
    a.expectKeys({"fps", "duration_s"});
    if (a.has("fps")) s.fps = a["fps"].number(0.01, 1000);
    if (a.has("duration_s")) s.duration = a["duration_s"].number(0, kMaxTime);
  }
  return s;
}

} // namespace

glm::dvec3 directionFromAngles(double azimuthDeg, double elevationDeg) {
  const double az = glm::radians(azimuthDeg), el = glm::radians(elevationDeg);
  return {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}

Scene readScene(const std::filesystem::path& path) {
  const nlohmann::json doc = readJsonFile(path);
  const JsonField root(doc, path.string());
  if (!root.isObject()) root.fail("expected a JSON object");
  if (!root.has("version")) return readVersion1(root, path);
  const int64_t version = root["version"].integer(1, 2);
  return version == 1 ? readVersion1(root, path) : readVersion2(root, path);
}

} // namespace btfx::scene
