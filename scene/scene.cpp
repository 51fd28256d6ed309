#include "scene/scene.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace btfx::scene {

engine::Camera CameraDesc::at(double t, int width, int height) const {
  if (kind == Kind::Calibrated) {
    engine::Camera c = calibrated;
    c.width = width, c.height = height;
    return c;
  }
  glm::dvec3 eyeAt, targetAt = target.at(t);
  if (kind == Kind::LookAt) {
    eyeAt = eye.at(t);
  } else {
    eyeAt = targetAt + radius.at(t) * directionFromAngles(azimuthDeg.at(t), elevationDeg.at(t));
  }
  return engine::lookAtCamera(eyeAt, targetAt, up, fovYDeg.at(t), width, height);
}

glm::dmat4 TransformDesc::at(double t) const {
  const glm::dvec3 r = glm::radians(rotationDeg.at(t));
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), translation.at(t));
  m = glm::rotate(m, r.z, glm::dvec3(0, 0, 1));
  m = glm::rotate(m, r.y, glm::dvec3(0, 1, 0));
  m = glm::rotate(m, r.x, glm::dvec3(1, 0, 0));
  return glm::scale(m, glm::dvec3(scale.at(t)));
}

glm::dmat4 BtfObjectDesc::objectToWorld(double t) const {
  return transform.at(t) * glm::rotate(glm::dmat4(1.0), glm::radians(turntableDeg.at(t)), glm::dvec3(0, 1, 0));
}

const CameraDesc* Scene::camera(const std::string& name) const {
  for (const CameraDesc& c : cameras)
    if (c.name == name) return &c;
  return nullptr;
}

bool BtfObjectDesc::analyticDeformation() const {
  for (const Track<double>* d : {&squash, &bendDegPerUnit, &twistDegPerUnit})
    if (d->animated() || d->at(0) != 0) return true;
  return false;
}

double Scene::length() const {
  if (duration > 0) return duration;
  double end = 0;
  const auto transformEnd = [](const TransformDesc& t) { return std::max({t.translation.end(), t.rotationDeg.end(), t.scale.end()}); };
  for (const CameraDesc& c : cameras)
    end = std::max({end, c.eye.end(), c.target.end(), c.radius.end(), c.elevationDeg.end(), c.azimuthDeg.end(), c.fovYDeg.end()});
  for (const LightDesc& l : lights) end = std::max({end, l.direction.end(), l.intensity.end()});
  for (const BtfObjectDesc& o : objects)
    end = std::max({end, transformEnd(o.transform), o.turntableDeg.end(), o.squash.end(), o.bendDegPerUnit.end(),
                          o.twistDegPerUnit.end()});
  for (const MeshObjectDesc& m : meshes) end = std::max(end, transformEnd(m.transform));
  return end;
}

} // namespace btfx::scene
