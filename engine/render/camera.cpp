#include "engine/render/camera.h"

#include <limits>

#include <cmath>
#include <numbers>

namespace btfx::engine {

glm::mat4 Camera::viewProjection() const {
  const double n = nearPlane, f = farPlane, w = width, h = height;
  glm::dmat4 p(0.0); // column-major: p[column][row]
  p[0][0] = 2.0 * fx / w;
  p[2][0] = (2.0 * cx + 1.0) / w - 1.0;
  p[1][1] = 2.0 * fy / h;
  p[2][1] = (2.0 * cy + 1.0) / h - 1.0;
  p[2][2] = f / (f - n);
  p[3][2] = -f * n / (f - n);
  p[2][3] = 1.0;
  return glm::mat4(p * worldToCamera);
}

glm::dvec2 Camera::project(const glm::dvec3& world) const {
  const glm::dvec4 c = worldToCamera * glm::dvec4(world, 1.0);
  return {fx * c.x / c.z + cx, fy * c.y / c.z + cy};
}

double Camera::depthFromBuffer(double d) const {
  if (d >= 1.0) return std::numeric_limits<double>::infinity();
  return farPlane * nearPlane / (farPlane - d * (farPlane - nearPlane)); // inverts p[2][2] and p[3][2] above
}

glm::dvec3 Camera::position() const {
  const glm::dmat3 r(worldToCamera);
  const glm::dvec3 t(worldToCamera[3]);
  return -glm::transpose(r) * t;
}

Camera lookAtCamera(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up, double fovYDegrees, int width,
                    int height) {
  const glm::dvec3 z = glm::normalize(target - eye);   // forward
  const glm::dvec3 x = glm::normalize(glm::cross(z, up)); // right (image x)
  const glm::dvec3 y = glm::cross(z, x);               // down (image y)
  glm::dmat4 m(1.0);
  for (int i = 0; i < 3; ++i) {
    m[i][0] = x[i];
    m[i][1] = y[i];
    m[i][2] = z[i];
  }
  m[3] = glm::dvec4(-glm::dot(x, eye), -glm::dot(y, eye), -glm::dot(z, eye), 1.0);
  Camera c;
  c.worldToCamera = m;
  c.width = width;
  c.height = height;
  c.fy = 0.5 * height / std::tan(0.5 * fovYDegrees * std::numbers::pi / 180.0);
  c.fx = c.fy;
  c.cx = 0.5 * (width - 1);
  c.cy = 0.5 * (height - 1);
  return c;
}

} // namespace btfx::engine
