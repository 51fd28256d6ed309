#include "engine/render/btf_model_pass.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "format/texel_lattice.h"
#include "engine/render/deformation.h"
#include "engine/vk/device.h"
#include "engine/vk/render_target.h"

namespace btfx::engine {
namespace {

uint32_t sideOf(size_t texels) {
  const size_t n = format::triangleSide(texels);
  if (n == 0) throw Failure(runtimeError("model texel count " + std::to_string(texels) + " is not a triangle number"));
  return uint32_t(n);
}

} // namespace

const char* renderPathName(RenderPath path) { return path == RenderPath::Decode ? "decode" : "factored"; }

static GraphicsState graphicsState(const TextureSource& source) {
  GraphicsState state = RenderTarget::graphicsState();
  state.alphaBlend = source.hasAlpha();
  return state;
}

static const GpuModel* factorsFor(TextureSource& source, RenderPath path) {
  if (path == RenderPath::Factored && source.gpuModel() == nullptr)
    throw Failure(inputError("", "path", "the factored path needs a compressed model (a raw database has no factors)"));
  return source.gpuModel();
}

BtfModelPass::BtfModelPass(const Device& device, TextureSource& source, RenderPath path, uint32_t cacheSlots)
    : device_(&device), source_(&source), path_(path), gpuModel_(factorsFor(source, path)), indices_(source.mesh().indices),
      side_(sideOf(source.grid().texels)), vertex_(device, path == RenderPath::Decode ? "decode.vert" : "factored.vert"),
      fragment_(device, path == RenderPath::Decode ? "decode.frag" : "factored.frag"),
      factorShader_(device, "factored_coefficients.comp"),
      pipeline_(Pipeline::graphics(device, vertex_, fragment_, graphicsState(source), sizeof(gpu::BtfModelConstants))),
      factorPipeline_(Pipeline::compute(device, factorShader_, sizeof(gpu::FactorConstants))),
      positions_(makeStorageBuffer<float>(device, source.mesh().positions)),
      indexBuffer_(makeStorageBuffer<uint32_t>(device, source.mesh().indices)),
      textureCache_(path == RenderPath::Decode ? cacheSlots : 1) {
  cache_ = TexelBuffer(device, path == RenderPath::Decode ? uint64_t(cacheSlots) * source.grid().texels : 1,
                       MemoryUse::DeviceLocal, "the texture cache");
  const VkDeviceSize coefficientFloats = path == RenderPath::Factored ? gpuModel_->coefficientCount() : 1;
  coefficients_ = Buffer(device, coefficientFloats * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal);
}

void BtfModelPass::upload(Buffer& buffer, const void* data, size_t bytes) {
  if (buffer.size() < bytes || buffer.mapped() == nullptr)
    buffer = Buffer(*device_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload);
  buffer.write(data, bytes);
}

FrameConditions BtfModelPass::withPresence(const FrameConditions& conditions) {
  FrameConditions c = conditions;
  if (source_->hasMissing() && !c.present) {
    const uint32_t lights = uint32_t(source_->grid().lights());
    c.present = [this, lights](uint32_t polygon, uint32_t view, uint32_t light) {
      return source_->present(polygon, view * lights + light);
    };
  }
  return c;
}

static bool sameLattice(const DirectionLattice& a, const DirectionLattice& b) {
  return a.azimuthCount == b.azimuthCount && a.azimuthStep == b.azimuthStep && a.elevationCount == b.elevationCount &&
         a.elevationStart == b.elevationStart && a.elevationStep == b.elevationStep;
}

// Deformations and caller-given presence cannot be compared cheaply: those frames are always planned.
static bool comparable(const FrameConditions& c) { return c.vertexRotations.empty() && !c.present; }

bool BtfModelPass::samePlan(const FrameConditions& c) const {
  return comparable(c) && lastPlan_ && lastPlan_->toCamera == c.toCamera && lastPlan_->toLight == c.toLight &&
         sameLattice(lastPlan_->views, c.views) && sameLattice(lastPlan_->lights, c.lights) &&
         std::equal(lastPlan_->visible.begin(), lastPlan_->visible.end(), c.visible.begin(), c.visible.end());
}

FrameStats BtfModelPass::prepare(VkCommandBuffer cmd, const FrameConditions& conditions) {
  const bool reuse = path_ == RenderPath::Decode && samePlan(conditions);
  FrameStats stats;
  if (reuse) {
    stats = {lastPlan_->texturesUsed, 0}; // the samples buffer and the cache hold the frame already
  } else {
    lastPlan_.reset(); // until this frame's plan is made: a failed plan is never reused
    const FrameConditions c = withPresence(conditions);
    stats = path_ == RenderPath::Decode ? prepareDecode(cmd, c) : prepareFactored(cmd, c);
    if (path_ == RenderPath::Decode && comparable(conditions))
      lastPlan_ = PlanKey{conditions.toCamera, conditions.toLight, conditions.views, conditions.lights,
                          {conditions.visible.begin(), conditions.visible.end()}, stats.texturesUsed};
  }
  recordMemoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  return stats;
}

FrameStats BtfModelPass::prepareDecode(VkCommandBuffer cmd, const FrameConditions& conditions) {
  const FramePlan plan = planFrame(indices_, conditions, textureCache_);
  std::vector<gpu::TriangleSamples> triangles(plan.samples.size() / 3);
  for (size_t t = 0; t < triangles.size(); ++t) {
    gpu::TriangleSamples& out = triangles[t];
    uint32_t count = 0;
    for (size_t corner = 0; corner < 3; ++corner) {
      const VertexSamples& s = plan.samples[t * 3 + corner];
      for (size_t n = 0; n < 9; ++n) {
        if (s.weight[n] == 0) continue;
        uint32_t e = 0;
        while (e < count && out.slot[e] != s.slot[n]) ++e;
        if (e == count) out.slot[e] = s.slot[n], out.weight[e] = glm::vec4(0), ++count;
        out.weight[e][int(corner)] += s.weight[n];
      }
    }
    out.count = count;
  }
  upload(samples_, triangles.data(), triangles.size() * sizeof(gpu::TriangleSamples));
  source_->record(cmd, plan.requests, cache_);
  return {plan.texturesUsed, plan.requests.size()};
}

FrameStats BtfModelPass::prepareFactored(VkCommandBuffer cmd, const FrameConditions& conditions) {
  const std::vector<VertexSamples> samples = sampleCorners(indices_, conditions);
  const uint32_t lights = uint32_t(source_->grid().lights());
  std::vector<gpu::TriangleConditions> triangles(samples.size() / 3);
  std::vector<uint64_t> used;
  for (size_t t = 0; t < triangles.size(); ++t)
    for (size_t corner = 0; corner < 3; ++corner)
      for (size_t n = 0; n < 9; ++n) {
        const size_t e = corner * 9 + n;
        const VertexSamples& s = samples[t * 3 + corner];
        triangles[t].texture[e] = s.view[n] * lights + s.light[n];
        triangles[t].weight[e] = s.weight[n];
        if (s.weight[n] > 0) used.push_back((uint64_t(t) << 32) | (s.view[n] * lights + s.light[n]));
      }
  std::sort(used.begin(), used.end());
  const size_t distinct = size_t(std::unique(used.begin(), used.end()) - used.begin());
  upload(samples_, triangles.data(), triangles.size() * sizeof(gpu::TriangleConditions));

  const format::Grid& g = gpuModel_->grid();
  const gpu::FactorConstants constants{uint32_t(g.texels), gpuModel_->stride(), uint32_t(g.views()),
                                       uint32_t(g.lightTheta), uint32_t(g.lightPhi), gpuModel_->polygons(),
                                       gpuModel_->factorsLo(), gpuModel_->factorsHi()};
  factorPipeline_.bind(cmd);
  factorPipeline_.pushBuffers(cmd, {gpuModel_->tensors().descriptor(), gpuModel_->floats().descriptor(), samples_.descriptor(),
                                    coefficients_.descriptor()});
  factorPipeline_.pushConstants(cmd, constants);
  const uint32_t tensors = gpuModel_->polygons() * gpuModel_->stride();
  vkCmdDispatch(cmd, (tensors + factorPipeline_.localSizeX() - 1) / factorPipeline_.localSizeX(), 1, 1);
  return {distinct, 0};
}

void BtfModelPass::draw(VkCommandBuffer cmd, const glm::mat4& objectToClip, bool alpha) const {
  const bool blend = alpha && source_->hasAlpha() && path_ == RenderPath::Decode;
  const gpu::BtfModelConstants constants{objectToClip, uint32_t(source_->grid().texels), side_, source_->channels(),
                                         source_->stride(), blend ? source_->channels() : BTFX_NO_ALPHA,
                                         gpuModel_ ? gpuModel_->factorsLo() : 0, gpuModel_ ? gpuModel_->factorsHi() : 0,
                                         gpuModel_ ? gpuModel_->colourSpace() : BTFX_COLOUR_RGB};
  pipeline_.bind(cmd);
  if (path_ == RenderPath::Decode)
    pipeline_.pushBuffers(cmd, {positions_.descriptor(), indexBuffer_.descriptor(), samples_.descriptor(), cache_.view()});
  else
    pipeline_.pushBuffers(cmd, {positions_.descriptor(), indexBuffer_.descriptor(), gpuModel_->tensors().descriptor(),
                                coefficients_.descriptor()});
  pipeline_.pushConstants(cmd, constants);
  vkCmdDraw(cmd, uint32_t(indices_.size()), 1, 0, 0);
}

void BtfModelPass::setPositions(std::span<const float> positions) {
  if (positions.size() * sizeof(float) != positions_.size())
    throw Failure(runtimeError("setPositions: the deformed mesh has a different vertex count"));
  positions_ = makeStorageBuffer<float>(*device_, positions);
}

ViewFrame::ViewFrame(const TextureSource& source, const BtfView& view) {
  const format::Grid& g = source.grid();
  const std::array<double, 4> step = source.stepDegrees();
  const double radians = view.turntableDegrees * std::numbers::pi / 180.0;
  const glm::dmat4 objectToWorld = glm::rotate(glm::dmat4(1.0), radians, glm::dvec3(0, 1, 0));
  const glm::dmat3 worldToObject = glm::transpose(glm::dmat3(objectToWorld));
  const std::array<double, 2> start = source.elevationStarts();
  conditions.views = {int(g.viewTheta), step[0], int(g.viewPhi), view.viewElevationStart.value_or(start[0]), step[1]};
  conditions.lights = {int(g.lightTheta), step[2], int(g.lightPhi), view.lightElevationStart.value_or(start[1]), step[3]};
  conditions.toCamera = worldToObject * view.camera.position();
  conditions.toLight = worldToObject * view.lightDirection;
  if (!view.deformedPositions.empty()) {
    rotations = vertexRotations(source.mesh(), view.deformedPositions);
    conditions.vertexRotations = rotations;
  }
  objectToClip = view.camera.viewProjection() * glm::mat4(objectToWorld);
  const std::vector<float>& positions = view.deformedPositions.empty() ? source.mesh().positions : view.deformedPositions;
  visible = visibleTriangles(source.mesh().indices, positions, glm::dvec3(worldToObject * view.camera.position()), objectToClip);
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
  device.submitAndWait([&](VkCommandBuffer cmd) {
    pass.prepare(cmd, frame.conditions);
    target.begin(cmd, view.background);
    pass.draw(cmd, frame.objectToClip, view.alpha);
    target.end(cmd);
  });
  return target.readback();
}

} // namespace btfx::engine
