#include <doctest/doctest.h>

#include "engine/vk/shader.h"
#include "shaders/layout.h"
#include "support/gpu_fixture.h"

using namespace btfx;

TEST_CASE("the layout of a shader is read back from its SPIR-V") {
  test::GpuFixture gpu;
  SUBCASE("compute: four storage buffers, push constants, the declared workgroup size") {
    engine::Shader shader(gpu.device(), "decode_terms.comp");
    const engine::ShaderInterface& in = shader.interface();
    CHECK(in.stage == VK_SHADER_STAGE_COMPUTE_BIT);
    REQUIRE(in.bindings.size() == 4);
    for (const auto& b : in.bindings) CHECK(b.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
    CHECK(in.usesPushConstants);
    CHECK(in.localSize[0] == BTFX_DECODE_GROUP);
    CHECK(in.localSize[1] == 1);
  }
  SUBCASE("vertex: one storage buffer of vertices") {
    engine::Shader shader(gpu.device(), "lit_mesh.vert");
    CHECK(shader.interface().stage == VK_SHADER_STAGE_VERTEX_BIT);
    REQUIRE(shader.interface().bindings.size() == 1);
    CHECK(shader.interface().bindings[0].binding == 0);
  }
  SUBCASE("a missing shader names the file it looked for") {
    CHECK_THROWS_WITH_AS(engine::Shader(gpu.device(), "no_such.comp"), doctest::Contains("no_such.comp.spv"), Failure);
  }
}

TEST_CASE("malformed SPIR-V is an error, not a crash") {
  CHECK_THROWS_AS(engine::reflectSpirv({1, 2, 3}, "tiny"), Failure);
  std::vector<uint32_t> words = {0x07230203, 0x00010500, 0, 5, 0, (0xffffu << 16) | 71u, 1};
  CHECK_THROWS_WITH_AS(engine::reflectSpirv({0x07230203, 0x00010500, 0, 100, 0}, "bound"), doctest::Contains("id bound too large"), Failure);
  CHECK_THROWS_WITH_AS(engine::reflectSpirv(words, "truncated"), doctest::Contains("truncated instruction"), Failure);
}
