#include "engine/render/lit_mesh_pass.h"

#include "engine/vk/device.h"
#include "engine/vk/render_target.h"

namespace btfx::engine {
LitMeshPass::LitMeshPass(const Device& device, const Mesh& mesh, VkFormat colorFormat)
    : vertex_(device, "lit_mesh.vert"), fragment_(device, "lit_mesh.frag"),
      pipeline_(Pipeline::graphics(device, vertex_, fragment_, RenderTarget::graphicsState(colorFormat), sizeof(gpu::LitMeshConstants))),
      vertices_(makeStorageBuffer<gpu::MeshVertex>(device, meshVertices(mesh))),
      indices_(device, mesh.indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, MemoryUse::Upload),
      indexCount_(uint32_t(mesh.indices.size())) {
  indices_.write(mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
}

void LitMeshPass::draw(VkCommandBuffer cmd, const gpu::LitMeshConstants& constants) const {
  pipeline_.bind(cmd);
  pipeline_.pushBuffers(cmd, {vertices_.descriptor()});
  pipeline_.pushConstants(cmd, constants);
  vkCmdBindIndexBuffer(cmd, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, indexCount_, 1, 0, 0, 0);
}

} // namespace btfx::engine

namespace btfx::engine {

image::ImageData renderLitMesh(const Device& device, const LitMeshScene& scene) {
  LitMeshPass pass(device, scene.mesh);
  RenderTarget target(device, uint32_t(scene.camera.width), uint32_t(scene.camera.height));
  gpu::LitMeshConstants constants{};
  constants.viewProjection = scene.camera.viewProjection();
  constants.lightDirection = glm::vec4(glm::normalize(scene.lightDirection), 0.0f);
  constants.albedo = glm::vec4(scene.albedo, scene.ambient);
  FrameContext frames(device, 1);
  Frame& f = frames.begin();
  target.begin(f.cmd(), scene.background);
  pass.draw(f.cmd(), constants);
  target.end(f.cmd());
  const Readback image = target.recordReadback(f);
  frames.submit();
  frames.wait();
  return image.image();
}

LitMeshScene defaultLitMeshScene(int width, int height) {
  LitMeshScene s;
  s.mesh = makeTorus(1.0f, 0.4f, 48, 24);
  s.camera = lookAtCamera({0.0, 2.2, 3.2}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 40.0, width, height);
  s.lightDirection = {-0.5f, 0.8f, 0.4f};
  s.albedo = {0.85f, 0.55f, 0.25f};
  s.ambient = 0.08f;
  s.background = {0.02f, 0.03f, 0.05f, 1.0f};
  return s;
}

} // namespace btfx::engine
