#include "engine/render/btf_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/render/deformation.h"
#include "engine/render/visibility.h"
#include "engine/vk/device.h"
#include "engine/vk/render_target.h"

namespace btfx::engine {

ViewFrame::ViewFrame(const TextureSource& source, const BtfView& view) {
  const format::Grid& g = source.grid();
  const std::array<double, 4> step = source.stepDegrees();
  const double radians = view.turntableDegrees * std::numbers::pi / 180.0;
  const glm::dmat4 objectToWorld = view.placement * glm::rotate(glm::dmat4(1.0), radians, glm::dvec3(0, 1, 0));
  const glm::dmat4 worldToObject = glm::inverse(objectToWorld);
  // The rotation alone (the transform's 3x3 over its uniform scale) turns directions into the object frame.
  const glm::dmat3 linear(objectToWorld);
  const glm::dmat3 worldToObjectRotation = glm::transpose(linear / std::cbrt(glm::determinant(linear)));
  const glm::dvec3 cameraInObject(worldToObject * glm::dvec4(view.camera.position(), 1.0));
  const std::array<double, 2> start = source.elevationStarts();
  conditions.views = {int(g.viewTheta), step[0], int(g.viewPhi), view.viewElevationStart.value_or(start[0]), step[1]};
  conditions.lights = {int(g.lightTheta), step[2], int(g.lightPhi), view.lightElevationStart.value_or(start[1]), step[3]};
  conditions.toCamera = cameraInObject;
  conditions.toLight = glm::normalize(worldToObjectRotation * view.lightDirection);
  if (!view.deformedPositions.empty()) {
    rotations = vertexRotations(source.mesh(), view.deformedPositions);
    conditions.vertexRotations = rotations;
  }
  objectToClip = view.camera.viewProjection() * glm::mat4(objectToWorld);
  const std::vector<float>& positions = view.deformedPositions.empty() ? source.mesh().positions : view.deformedPositions;
  visible = visibleTriangles(source.mesh().indices, positions, cameraInObject, objectToClip);
  conditions.visible = visible;
}

uint32_t cacheSlotsFor(const TextureSource& source, bool deformed) {
  // A polygon references at most nine textures when its corners share conditions (no deformation) and
  // 27 when each corner has its own.
  return uint32_t(std::max<size_t>(64, source.mesh().triangleCount() * (deformed ? 27 : 9)));
}

image::ImageData renderBtfModel(const Device& device, const format::Model& model, const BtfView& view) {
  ModelTextureSource source(device, model);
  return renderView(device, source, view);
}

image::ImageData renderView(const Device& device, TextureSource& source, const BtfView& view) {
  const ViewFrame frame(source, view);
  BtfModelPass pass(device, source, view.path, cacheSlotsFor(source, !view.deformedPositions.empty()));
  if (!view.deformedPositions.empty()) pass.setPositions(view.deformedPositions);
  RenderTarget target(device, uint32_t(view.camera.width), uint32_t(view.camera.height));
  FrameContext frames(device, 1);
  Frame& f = frames.begin();
  pass.prepare(f, frame.conditions);
  target.begin(f.cmd(), view.background);
  pass.draw(f, frame.objectToClip, view.alpha);
  target.end(f.cmd());
  const Readback image = target.recordReadback(f);
  frames.submit();
  frames.wait();
  return image.image();
}

} // namespace btfx::engine
