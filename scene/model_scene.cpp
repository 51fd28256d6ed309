#include "scene/model_scene.h"

#include <cmath>

#include "base/error.h"
#include "image/image_data.h"

namespace btfx::scene {
namespace {

constexpr double kOrbitSeconds = 10;   // one turn of the camera: the 10-second orbit
constexpr double kFovYDeg = 40;
constexpr double kElevationDeg = 20;   // a little above the object, as a person looks at it
constexpr double kFill = 0.8;          // of the frame's height the bounding sphere takes

} // namespace

Scene modelScene(const std::filesystem::path& source) {
  const std::string ext = image::lowerExtension(source);
  if (ext != ".btfm" && ext != ".btfdb")
    throw Failure(inputError(source.string(), "", "expected a scene (.json), a compressed model (.btfm) or a raw database (.btfdb)"));
  std::error_code ec;
  if (!std::filesystem::is_regular_file(source, ec)) throw Failure(inputError(source.string(), "", "cannot open: no such file"));
  Scene s;
  s.file = source;
  s.width = 960, s.height = 540;
  s.background = {0.05f, 0.06f, 0.08f, 1.0f};
  CameraDesc orbit;
  orbit.name = "orbit";
  orbit.kind = CameraDesc::Kind::Orbit;
  orbit.target = Track<glm::dvec3>(glm::dvec3(0.0));
  orbit.radius = Track<double>(1.0);
  orbit.elevationDeg = Track<double>(kElevationDeg);
  orbit.azimuthDeg.keys = {{0.0, 0.0}, {kOrbitSeconds, 360.0}};
  orbit.fovYDeg = Track<double>(kFovYDeg);
  s.cameras.push_back(orbit);
  LightDesc light;
  light.direction = Track<glm::dvec3>(directionFromAngles(30, 50));
  light.shadows = false; // nothing else to shadow
  s.lights.push_back(light);
  BtfObjectDesc object;
  object.name = source.stem().string();
  (ext == ".btfm" ? object.model : object.database) = source;
  s.objects.push_back(object);
  s.fps = 24;
  s.duration = kOrbitSeconds;
  return s;
}

void frameModelScene(Scene& scene, const glm::dvec3& centre, double radius) {
  CameraDesc& c = scene.cameras.at(0);
  c.target = Track<glm::dvec3>(centre);
  c.radius = Track<double>(radius / std::sin(glm::radians(0.5 * kFovYDeg * kFill)));
}

} // namespace btfx::scene
