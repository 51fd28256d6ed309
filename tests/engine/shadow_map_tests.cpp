// Shadow maps (engine/render/shadow_map.h): a closed mesh casts with its back faces culled, and its map
// is the one it casts from both sides. Were the culled winding wrong (the light's clip space mirrors the
// world), the map would hold the far faces' depths and differ wherever the mesh covers it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/render/mesh.h"
#include "engine/render/pbr_mesh_pass.h"
#include "engine/render/shadow_map.h"
#include "engine/vk/frame_context.h"
#include "support/gpu_fixture.h"

using namespace btfx;

namespace {

constexpr uint32_t kSize = 64;

// The map `mesh` casts from a light up and to the side, with its back faces culled or not: as a CG mesh
// (PbrMeshPass) or as a captured object's mesh (ShadowCasterPass::drawBtf's buffers).
std::vector<uint32_t> castMap(const engine::Device& device, const engine::Mesh& mesh, bool closed, const glm::mat4& objectToWorld,
                              bool captured = false) {
  engine::ShadowAtlas atlas(device, kSize, 1);
  engine::ShadowCasterPass casters(device);
  engine::PbrMeshPass pass(device, mesh, closed, 1);
  const engine::Buffer positions = engine::makeStorageBuffer<float>(device, mesh.positions);
  const engine::Buffer indices = engine::makeStorageBuffer<uint32_t>(device, mesh.indices);
  const glm::mat4 lightClip(engine::ShadowAtlas::lightViewProjection(glm::dvec3(0.4, 1.0, 0.3), glm::dvec3(0.0), 2.0));
  engine::Buffer readback(device, atlas.bytes(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, engine::MemoryUse::Readback);
  engine::FrameContext frames(device, 1);
  engine::Frame& frame = frames.begin();
  atlas.beginFrame(frame.cmd());
  atlas.beginMap(frame.cmd());
  if (captured)
    casters.drawBtf(frame.cmd(), positions.descriptor(), indices.descriptor(), uint32_t(mesh.indices.size()), lightClip * objectToWorld, 7,
                    closed);
  else
    pass.castShadow(frame.cmd(), casters, lightClip * objectToWorld, 7);
  atlas.endMap(frame.cmd(), 0);
  atlas.endFrame(frame.cmd());
  engine::recordMemoryBarrier(frame.cmd(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                              VK_ACCESS_2_TRANSFER_READ_BIT);
  const VkBufferCopy region{0, 0, atlas.bytes()};
  vkCmdCopyBuffer(frame.cmd(), atlas.buffer().handle(), readback.handle(), 1, &region);
  frames.submit();
  frames.wait();
  std::vector<uint32_t> texels(kSize * kSize);
  std::memcpy(texels.data(), readback.mapped(), texels.size() * sizeof(uint32_t));
  return texels;
}

} // namespace

TEST_CASE("a closed mesh casts the same shadow map with its back faces culled as from both sides") {
  test::GpuFixture gpu;
  const glm::mat4 turned = glm::rotate(glm::mat4(1.0f), 0.5f, glm::vec3(0.3f, 1.0f, 0.2f));
  for (const engine::Mesh& mesh : {engine::makeBox(1.6f, 0.8f, 1.2f), engine::makeSphere(1.0f, 24, 12), engine::makeTorus(1.0f, 0.35f, 32, 12)}) {
    for (const bool captured : {false, true}) {
      const std::vector<uint32_t> culled = castMap(gpu.device(), mesh, true, turned, captured),
                                  both = castMap(gpu.device(), mesh, false, turned, captured);
      const size_t covered = size_t(std::count_if(both.begin(), both.end(), [](uint32_t t) { return t != BTFX_SHADOW_EMPTY_TEXEL; }));
      CHECK(covered > kSize * kSize / 10); // the mesh is in the map
      CHECK(std::count_if(both.begin(), both.end(), [](uint32_t t) { return (t & 0xFFFFu) == 7u; }) == long(covered));
      CHECK(culled == both);
    }
  }
}

TEST_CASE("a shadow map's receiver area holds the points' texels with a margin, clamped to the map") {
  test::GpuFixture gpu;
  const engine::ShadowAtlas atlas(gpu.device(), kSize, 1);
  const std::vector<glm::dvec2> everywhere{{-1.0, -1.0}, {1.0, 1.0}};
  const VkRect2D all = atlas.receiverArea(everywhere);
  CHECK((all.offset.x == 0 && all.offset.y == 0 && all.extent.width == kSize && all.extent.height == kSize));
  const std::vector<glm::dvec2> centre{{0.0, 0.0}, {0.1, -0.05}};
  const VkRect2D small = atlas.receiverArea(centre);
  // Texel coordinates (p * 0.5 + 0.5) * 64 - 0.5: 31.5 .. 34.7 across, 29.9 .. 31.5 down; four texels more each way.
  CHECK(small.offset.x == 27);
  CHECK(small.offset.y == 25);
  CHECK(small.offset.x + int32_t(small.extent.width) == 40);
  CHECK(small.offset.y + int32_t(small.extent.height) == 37);
}
