#include "engine/render/pbr_mesh_pass.h"

#include <algorithm>

#include "base/error.h"
#include "engine/vk/device.h"
#include "engine/render/shadow_map.h"
#include "engine/vk/render_target.h"

namespace btfx::engine {

namespace {

// The vertex shader for the levels, once each is checked to have what that shader reads.
const char* vertexShaderFor(std::span<const MeshLevel> levels, bool textured) {
  if (levels.empty()) throw Failure(runtimeError("PbrMeshPass: no mesh"));
  for (const MeshLevel& level : levels) {
    if (level.mesh.normals.size() != level.mesh.positions.size()) throw Failure(runtimeError("PbrMeshPass: the mesh has no shading normals"));
    if (textured && level.mesh.texcoords.size() != 2 * level.mesh.vertexCount())
      throw Failure(runtimeError("PbrMeshPass: a textured material on a mesh without texture coordinates"));
  }
  return textured ? "pbr_mesh_textured.vert" : "pbr_mesh.vert";
}

// Every level's vertices, one after another.
std::vector<gpu::MeshVertex> levelVertices(std::span<const MeshLevel> levels) {
  std::vector<gpu::MeshVertex> all;
  for (const MeshLevel& level : levels) {
    const std::vector<gpu::MeshVertex> v = meshVertices(level.mesh);
    all.insert(all.end(), v.begin(), v.end());
  }
  return all;
}

size_t indexTotal(std::span<const MeshLevel> levels) {
  size_t n = 0;
  for (const MeshLevel& level : levels) n += level.mesh.indices.size();
  return n;
}

} // namespace

PbrMeshPass::PbrMeshPass(const Device& device, const Mesh& mesh, bool closed, uint32_t lights, VkFormat colorFormat,
                         const image::ImageData* baseColorTexture)
    : PbrMeshPass(device, singleLevel(mesh), closed, lights, colorFormat, baseColorTexture) {}

PbrMeshPass::PbrMeshPass(const Device& device, std::span<const MeshLevel> levels, bool closed, uint32_t lights, VkFormat colorFormat,
                         const image::ImageData* baseColorTexture)
    : vertex_(device, vertexShaderFor(levels, baseColorTexture != nullptr)),
      fragment_(device, baseColorTexture ? "pbr_mesh_textured.frag" : "pbr_mesh.frag"),
      pipeline_(Pipeline::graphics(device, vertex_, fragment_,
                                   [closed, lights, colorFormat] {
                                     GraphicsState s = RenderTarget::graphicsState(colorFormat);
                                     // Culling saves shading what the front hides (llvmpipe shades before depth).
                                     s.cullMode = closed ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
                                     s.fragmentConstants = {std::clamp<uint32_t>(lights, 1, BTFX_MAX_LIGHTS)};
                                     return s;
                                   }(),
                                   sizeof(gpu::PbrMeshConstants))),
      vertices_(makeStorageBuffer<gpu::MeshVertex>(device, levelVertices(levels))),
      indices_(device, indexTotal(levels) * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, MemoryUse::Upload),
      noAtlas_(ShadowAtlas::emptyAtlas(device)), lights_(std::clamp<uint32_t>(lights, 1, BTFX_MAX_LIGHTS)), closed_(closed) {
  if (baseColorTexture) texture_.emplace(device, *baseColorTexture);
  std::vector<uint32_t> indices; // each level's indices into its own vertices, after the levels before it
  uint32_t firstVertex = 0;
  for (const MeshLevel& level : levels) {
    levels_.push_back({uint32_t(indices.size()), uint32_t(level.mesh.indices.size())});
    chordErrors_.push_back(level.chordError);
    for (const uint32_t i : level.mesh.indices) indices.push_back(firstVertex + i);
    firstVertex += uint32_t(level.mesh.vertexCount());
  }
  indices_.write(indices.data(), indices.size() * sizeof(uint32_t));
}

size_t PbrMeshPass::levelFor(double pixelsPerUnit, double tolerance) const {
  return coarsestLevelWithin(chordErrors_, pixelsPerUnit, tolerance);
}

void PbrMeshPass::draw(Frame& frame, const PbrLighting& lighting, const glm::mat4& objectToWorld, const PbrMaterial& material,
                       size_t level) const {
  const Level& l = levels_.at(level);
  gpu::PbrShading shading{};
  const float roughness = std::clamp(material.roughness, 0.03f, 1.0f), metallic = std::clamp(material.metallic, 0.0f, 1.0f);
  const float alpha = roughness * roughness;
  shading.diffuse = glm::vec4((1.0f - metallic) * material.baseColor, alpha * alpha);
  shading.f0 = glm::vec4(metallic * material.baseColor, 0.04f * (1.0f - metallic));
  shading.cameraPosition = glm::vec4(lighting.cameraPosition, 1.0f);
  shading.ambient = glm::vec4(lighting.ambient * material.baseColor, 0.0f);
  if (lighting.lights.size() > lights_)
    throw Failure(runtimeError("PbrMeshPass: " + std::to_string(lighting.lights.size()) + " lights, but the pass was made for " +
                               std::to_string(lights_)));
  shading.lightCount = uint32_t(lighting.lights.size());
  for (uint32_t i = 0; i < shading.lightCount; ++i)
    shading.lights[i] = {glm::vec4(glm::normalize(lighting.lights[i].direction), 0.0f), glm::vec4(lighting.lights[i].radiance, 0.0f),
                         lighting.shadowAtlas ? lighting.lights[i].shadow : ShadowAtlas::none()};
  for (uint32_t i = shading.lightCount; i < lights_; ++i) // the shader shades every light it was made for: black ones
    shading.lights[i] = {glm::vec4(0.0f, 1.0f, 0.0f, 0.0f), glm::vec4(0.0f), ShadowAtlas::none()};
  const BufferRange range = frame.upload(&shading, sizeof shading);
  const gpu::PbrMeshConstants constants{lighting.worldToClip * objectToWorld, objectToWorld};
  const VkCommandBuffer cmd = frame.cmd();
  pipeline_.bind(cmd);
  const VkBufferView atlas = lighting.shadowAtlas ? lighting.shadowAtlas : noAtlas_.view();
  if (texture_) pipeline_.pushBuffers(cmd, {vertices_.descriptor(), range.descriptor(), atlas, texture_->descriptor()});
  else pipeline_.pushBuffers(cmd, {vertices_.descriptor(), range.descriptor(), atlas});
  pipeline_.pushConstants(cmd, constants);
  vkCmdBindIndexBuffer(cmd, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, l.indexCount, 1, l.firstIndex, 0, 0);
}

gpu::ShadowLookup DirectionalLight::noShadow() { return ShadowAtlas::none(); }

void PbrMeshPass::castShadow(VkCommandBuffer cmd, const ShadowCasterPass& casters, const glm::mat4& objectToLightClip,
                             uint32_t casterId, size_t level) const {
  const Level& l = levels_.at(level);
  casters.drawMesh(cmd, vertices_.descriptor(), indices_.handle(), l.firstIndex, l.indexCount, objectToLightClip, casterId, closed_);
}

} // namespace btfx::engine
