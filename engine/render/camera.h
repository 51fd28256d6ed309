#pragma once
// Cameras in the capture format's convention: an OpenCV pinhole (x right, y down, z forward, pixel
// centres at integer coordinates) with intrinsics K and a rigid world_to_camera transform. Vulkan's clip
// space also has y down, so the projection needs no flip.
#include <glm/glm.hpp>

namespace btfx::engine {

struct Camera {
  double fx = 0, fy = 0, cx = 0, cy = 0; // K in pixels
  glm::dmat4 worldToCamera{1.0};         // rigid
  int width = 0, height = 0;             // image size in pixels
  double nearPlane = 0.01, farPlane = 100.0;

  // World to Vulkan clip space; a point that projects to pixel (u, v) in OpenCV terms lands on the
  // centre of framebuffer pixel (u, v).
  glm::mat4 viewProjection() const;
  // Pixel coordinates (OpenCV convention) of a world point.
  glm::dvec2 project(const glm::dvec3& world) const;
  // Camera centre in world coordinates.
  glm::dvec3 position() const;
  // The camera-space depth (along the optical axis, world units) of a depth-buffer value viewProjection()
  // wrote; +infinity for 1, the far plane a cleared buffer holds.
  double depthFromBuffer(double d) const;
};

// A camera at `eye` looking at `target` with `up` roughly up in the image, vertical field of view in degrees,
// principal point at the image centre.
Camera lookAtCamera(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up, double fovYDegrees, int width,
                    int height);

} // namespace btfx::engine
