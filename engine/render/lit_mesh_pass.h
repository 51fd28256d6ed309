#pragma once
// Draws a conventional CG mesh, Lambert-lit by one directional light, into a RenderTarget frame: the
// raster path that CI diffs and that compressed models will share a depth buffer with.
#include "engine/vk/buffer.h"
#include "engine/render/mesh.h"
#include "engine/vk/pipeline.h"
#include "engine/vk/render_target.h"
#include "engine/vk/shader.h"

#include <array>

namespace btfx::engine {

class Device;

class LitMeshPass {
public:
  // `colorFormat`: that of the RenderTarget it draws into.
  LitMeshPass(const Device& device, const Mesh& mesh, VkFormat colorFormat = RenderTarget::kColorFormat);
  // Records the draw; call between RenderTarget::begin() and end().
  void draw(VkCommandBuffer cmd, const gpu::LitMeshConstants& constants) const;

private:
  Shader vertex_, fragment_;
  Pipeline pipeline_;
  Buffer vertices_, indices_;
  uint32_t indexCount_;
};

} // namespace btfx::engine

#include "engine/render/camera.h"
#include "image/image_data.h"

namespace btfx::engine {

struct LitMeshScene {
  Mesh mesh;
  Camera camera;
  glm::vec3 lightDirection{0, 1, 0}; // toward the light, world frame; normalised here
  glm::vec3 albedo{0.8f, 0.8f, 0.8f};
  float ambient = 0.1f;
  std::array<float, 4> background{0, 0, 0, 1};
};

// Renders one frame headless and reads it back (linear RGBA).
image::ImageData renderLitMesh(const Device& device, const LitMeshScene& scene);

// The built-in test scene: a torus seen from above the equator, lit from the upper left.
LitMeshScene defaultLitMeshScene(int width, int height);

} // namespace btfx::engine
