#include "engine/btf_model_pass.h"

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "compress/synthetic_btf.h"
#include "engine/deformation.h"
#include "engine/device.h"
#include "engine/render_target.h"

namespace btfx::engine {
namespace {

uint32_t sideOf(size_t texels) {
  const size_t n = compress::triangleSide(texels);
  if (n == 0) throw Failure(runtimeError("model texel count " + std::to_string(texels) + " is not a triangle number"));
  return uint32_t(n);
}

} // namespace

BtfModelPass::BtfModelPass(const Device& device, const compress::Model& model, uint32_t cacheSlots)
    : device_(&device), gpuModel_(device, model), indices_(model.mesh.indices), side_(sideOf(model.grid.texels)),
      decode_(device), vertex_(device, "btf_model.vert"), fragment_(device, "btf_model.frag"),
      pipeline_(Pipeline::graphics(device, vertex_, fragment_, RenderTarget::graphicsState(), sizeof(gpu::BtfModelConstants))),
      positions_(makeStorageBuffer<float>(device, model.mesh.positions)),
      indexBuffer_(makeStorageBuffer<uint32_t>(device, model.mesh.indices)),
      cache_(device, VkDeviceSize(cacheSlots) * model.channels * model.grid.texels * sizeof(float),
             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal),
      textureCache_(cacheSlots) {}

const FramePlan& BtfModelPass::prepare(VkCommandBuffer cmd, const FrameConditions& conditions) {
  plan_ = planFrame(indices_, conditions, textureCache_);
  std::vector<gpu::TriangleSamples> triangles(plan_.samples.size() / 3);
  for (size_t t = 0; t < triangles.size(); ++t)
    for (size_t corner = 0; corner < 3; ++corner)
      for (size_t n = 0; n < 9; ++n) {
        const size_t e = corner * 9 + n;
        triangles[t].slot[e / 4][int(e % 4)] = plan_.samples[t * 3 + corner].slot[n];
        triangles[t].weight[e / 4][int(e % 4)] = plan_.samples[t * 3 + corner].weight[n];
      }
  samples_ = makeStorageBuffer<gpu::TriangleSamples>(*device_, triangles);
  if (!plan_.requests.empty()) {
    requests_ = makeStorageBuffer<gpu::DecodeRequest>(*device_, plan_.requests);
    decode_.record(cmd, gpuModel_, requests_, uint32_t(plan_.requests.size()), cache_);
  }
  recordMemoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
  return plan_;
}

void BtfModelPass::draw(VkCommandBuffer cmd, const glm::mat4& objectToClip) const {
  const gpu::BtfModelConstants constants{objectToClip, uint32_t(gpuModel_.grid().texels), side_, gpuModel_.channels(), 0};
  pipeline_.bind(cmd);
  pipeline_.pushBuffers(cmd, {positions_.descriptor(), indexBuffer_.descriptor(), samples_.descriptor(), cache_.descriptor()});
  pipeline_.pushConstants(cmd, constants);
  vkCmdDraw(cmd, uint32_t(indices_.size()), 1, 0, 0);
}

void BtfModelPass::setPositions(std::span<const float> positions) {
  if (positions.size() * sizeof(float) != positions_.size())
    throw Failure(runtimeError("setPositions: the deformed mesh has a different vertex count"));
  positions_ = makeStorageBuffer<float>(*device_, positions);
}

ImageData renderBtfModel(const Device& device, const compress::Model& model, const BtfView& view) {
  const compress::Grid& g = model.grid;
  const double radians = view.turntableDegrees * std::numbers::pi / 180.0;
  const glm::dmat4 objectToWorld = glm::rotate(glm::dmat4(1.0), radians, glm::dvec3(0, 1, 0));
  const glm::dmat3 worldToObject = glm::transpose(glm::dmat3(objectToWorld));

  FrameConditions c;
  c.views = {int(g.viewTheta), model.stepDegrees[0], int(g.viewPhi), view.viewElevationStart, model.stepDegrees[1]};
  c.lights = {int(g.lightTheta), model.stepDegrees[2], int(g.lightPhi), view.lightElevationStart, model.stepDegrees[3]};
  c.toCamera = worldToObject * view.camera.position();
  c.toLight = worldToObject * view.lightDirection;
  std::vector<glm::dmat3> rotations;
  if (!view.deformedPositions.empty()) {
    rotations = vertexRotations(model.mesh, view.deformedPositions);
    c.vertexRotations = rotations;
  }

  // A polygon references at most nine textures when its corners share conditions (no deformation) and
  // 27 when each corner has its own.
  const size_t perPolygon = view.deformedPositions.empty() ? 9 : 27;
  BtfModelPass pass(device, model, uint32_t(std::max<size_t>(64, model.polygonCount() * perPolygon)));
  if (!view.deformedPositions.empty()) pass.setPositions(view.deformedPositions);
  RenderTarget target(device, uint32_t(view.camera.width), uint32_t(view.camera.height));
  const glm::mat4 objectToClip = view.camera.viewProjection() * glm::mat4(objectToWorld);
  device.submitAndWait([&](VkCommandBuffer cmd) {
    pass.prepare(cmd, c);
    target.begin(cmd, view.background);
    pass.draw(cmd, objectToClip);
    target.end(cmd);
  });
  return target.readback();
}

} // namespace btfx::engine
