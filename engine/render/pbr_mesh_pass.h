#pragma once
// Draws a conventional CG mesh of a scene into a RenderTarget frame, sharing its depth buffer with the
// captured objects: a metallic-roughness material under the scene's directional lights
// (shaders/pbr_mesh.frag.glsl), its base colour times a texture where it has one. Per-draw data goes to
// the frame's upload ring, so frames may be in flight.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/render/mesh.h"
#include "engine/render/mesh_lod.h"
#include "engine/vk/buffer.h"
#include "engine/vk/frame_context.h"
#include "engine/vk/pipeline.h"
#include "engine/vk/render_target.h"
#include "engine/vk/shader.h"
#include "engine/vk/texel_buffer.h"
#include "engine/vk/texture.h"
#include "shaders/layout.h"

namespace btfx::engine {

class Device;

struct PbrMaterial {
  glm::vec3 baseColor{0.8f}; // times the pass's texture where it has one
  float roughness = 0.5f;
  float metallic = 0.0f;
};

struct DirectionalLight {
  glm::vec3 direction{0, 1, 0}; // toward the light, world frame (normalised here)
  glm::vec3 radiance{1.0f};     // colour x intensity
  // Its shadow map lookup from the world frame (ShadowAtlas::lookup), or none.
  gpu::ShadowLookup shadow = noShadow();
  static gpu::ShadowLookup noShadow();
};

// What every mesh of a frame shares: the camera and the lights (at most BTFX_MAX_LIGHTS).
struct PbrLighting {
  glm::mat4 worldToClip{1.0f};
  glm::vec3 cameraPosition{0.0f};
  glm::vec3 ambient{0.0f};
  std::vector<DirectionalLight> lights;
  // The shadow atlas the lights' lookups read (ShadowAtlas::view()); null: no shadows.
  VkBufferView shadowAtlas = VK_NULL_HANDLE;
};

class ShadowCasterPass;

class PbrMeshPass {
public:
  // The mesh needs shading normals (addShadingNormals for one read from a file). A closed mesh (the box,
  // sphere and torus primitives) is drawn with its back faces culled, counter-clockwise seen from outside;
  // any other (planes, files, which may be open or wound either way) from both sides.
  // `lights`: the most lights a draw passes (1 .. BTFX_MAX_LIGHTS), which the fragment shader's loop is
  // specialised for; the scene's light count. `colorFormat`: that of the RenderTarget it draws into.
  // `baseColorTexture`: the material's texture (linear pixels; the mesh needs texture coordinates), or
  // null for none: then the pass uses the shaders without texture coordinates, which cost nothing extra.
  PbrMeshPass(const Device& device, const Mesh& mesh, bool closed = false, uint32_t lights = BTFX_MAX_LIGHTS,
              VkFormat colorFormat = RenderTarget::kColorFormat, const image::ImageData* baseColorTexture = nullptr);
  // The same surface at levels of detail, finest first (mesh_lod.h): one vertex and one index buffer
  // hold them all, and each draw picks one.
  PbrMeshPass(const Device& device, std::span<const MeshLevel> levels, bool closed, uint32_t lights, VkFormat colorFormat,
              const image::ImageData* baseColorTexture);
  // The coarsest level whose chord error stays within `tolerance` pixels (or map texels) where one mesh
  // unit spans `pixelsPerUnit` of them (coarsestLevelWithin).
  size_t levelFor(double pixelsPerUnit, double tolerance = 1.0) const;
  // Records the draw of `level`; call between RenderTarget::begin() and end().
  void draw(Frame& frame, const PbrLighting& lighting, const glm::mat4& objectToWorld, const PbrMaterial& material,
            size_t level = 0) const;
  // Records `level` into a shadow map (between ShadowAtlas::beginMap and endMap): a closed mesh with its
  // back faces culled, as it is drawn.
  void castShadow(VkCommandBuffer cmd, const ShadowCasterPass& casters, const glm::mat4& objectToLightClip, uint32_t casterId,
                  size_t level = 0) const;

private:
  Shader vertex_, fragment_;
  Pipeline pipeline_;
  Buffer vertices_, indices_;
  TexelBuffer noAtlas_; // bound where the frame has no shadow maps
  std::optional<Texture> texture_;
  struct Level {
    uint32_t firstIndex, indexCount;
  };
  std::vector<Level> levels_;
  std::vector<double> chordErrors_; // per level
  uint32_t lights_;
  bool closed_;
};

} // namespace btfx::engine
