#include "engine/render/btf_model_pass.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "format/texel_lattice.h"
#include "engine/render/deformation.h"
#include "engine/render/shadow_map.h"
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

static GraphicsState graphicsState(const TextureSource& source, VkFormat colorFormat, bool additive = false) {
  GraphicsState state = RenderTarget::graphicsState(colorFormat);
  state.alphaBlend = source.hasAlpha();
  state.additiveBlend = additive;
  return state;
}

static const GpuModel* factorsFor(TextureSource& source, RenderPath path) {
  if (path == RenderPath::Factored && source.gpuModel() == nullptr)
    throw Failure(inputError("", "path", "the factored path needs a compressed model (a raw database has no factors)"));
  return source.gpuModel();
}

BtfModelPass::BtfModelPass(const Device& device, TextureSource& source, RenderPath path, uint32_t cacheSlots, VkFormat colorFormat)
    : device_(&device), source_(&source), path_(path), gpuModel_(factorsFor(source, path)), indices_(source.mesh().indices),
      side_(sideOf(source.grid().texels)), colorFormat_(colorFormat), vertex_(device, path == RenderPath::Decode ? "decode.vert" : "factored.vert"),
      fragment_(device, path == RenderPath::Decode ? "decode.frag" : "factored.frag"),
      factorShader_(device, "factored_coefficients.comp"),
      pipeline_(Pipeline::graphics(device, vertex_, fragment_, graphicsState(source, colorFormat), sizeof(gpu::BtfModelConstants))),
      factorPipeline_(Pipeline::compute(device, factorShader_, sizeof(gpu::FactorConstants))),
      positions_(std::make_shared<Buffer>(makeStorageBuffer<float>(device, source.mesh().positions))),
      indexBuffer_(makeStorageBuffer<uint32_t>(device, source.mesh().indices)),
      textureCache_(path == RenderPath::Decode ? cacheSlots : 1) {
  cache_ = TexelBuffer(device, path == RenderPath::Decode ? uint64_t(cacheSlots) * source.grid().texels : 1,
                       MemoryUse::DeviceLocal, "the texture cache");
  coefficients_ = TexelBuffer(device, path == RenderPath::Factored ? gpuModel_->coefficientCount() : 1, MemoryUse::DeviceLocal,
                              "the factored path's coefficients");
  noAtlas_ = ShadowAtlas::emptyAtlas(device);
}

void BtfModelPass::upload(const void* data, size_t bytes) {
  samples_.reset();
  for (std::shared_ptr<Buffer>& b : samplesPool_)
    if (b.use_count() == 1) { // no frame in flight draws with it
      if (b->size() < bytes) *b = Buffer(*device_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload);
      samples_ = b;
      break;
    }
  if (!samples_)
    samples_ = samplesPool_.emplace_back(
        std::make_shared<Buffer>(*device_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload));
  samples_->write(data, bytes);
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

FrameStats BtfModelPass::prepare(Frame& frame, const FrameConditions& conditions) {
  const VkCommandBuffer cmd = frame.cmd();
  // Frames still in flight may read the cache slots and the coefficients this frame writes.
  recordMemoryBarrier(cmd, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                      VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, 0);
  const bool reuse = path_ == RenderPath::Decode && samePlan(conditions);
  FrameStats stats;
  if (reuse) {
    stats = {lastPlan_->texturesUsed, 0}; // the samples buffer and the cache hold the frame already
  } else {
    lastPlan_.reset(); // until this frame's plan is made: a failed plan is never reused
    source_->willPlan(conditions.visible);
    const FrameConditions c = withPresence(conditions);
    stats = path_ == RenderPath::Decode ? prepareDecode(frame, c) : prepareFactored(frame, c);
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

FrameStats BtfModelPass::prepareDecode(Frame& frame, const FrameConditions& conditions) {
  FramePlan plan = planFrame(indices_, conditions, textureCache_);
  const size_t ahead = prefetch_.plan(indices_, conditions, textureCache_, plan.requests);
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
  upload(triangles.data(), triangles.size() * sizeof(gpu::TriangleSamples));
  source_->record(frame, plan.requests, cache_);
  return {plan.texturesUsed, plan.requests.size(), ahead};
}

FrameStats BtfModelPass::prepareFactored(Frame& frame, const FrameConditions& conditions) {
  const VkCommandBuffer cmd = frame.cmd();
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
  std::vector<uint32_t> drawn; // triangles with samples: their factors must be on the GPU
  for (size_t k = 0; k < distinct; ++k)
    if (drawn.empty() || drawn.back() != uint32_t(used[k] >> 32)) drawn.push_back(uint32_t(used[k] >> 32));
  source_->gpuModel()->ensure(drawn);
  upload(triangles.data(), triangles.size() * sizeof(gpu::TriangleConditions));

  const format::Grid& g = gpuModel_->grid();
  const gpu::FactorConstants constants{uint32_t(g.texels), gpuModel_->stride(), uint32_t(g.views()),
                                       uint32_t(g.lightTheta), uint32_t(g.lightPhi), gpuModel_->polygons(),
                                       gpuModel_->factorsLo(), gpuModel_->factorsHi()};
  factorPipeline_.bind(cmd);
  factorPipeline_.pushBuffers(cmd, {gpuModel_->tensors().descriptor(), gpuModel_->floats().descriptor(), samples_->descriptor(),
                                    coefficients_.view()});
  factorPipeline_.pushConstants(cmd, constants);
  const uint32_t tensors = gpuModel_->polygons() * gpuModel_->stride();
  vkCmdDispatch(cmd, (tensors + factorPipeline_.localSizeX() - 1) / factorPipeline_.localSizeX(), 1, 1);
  return {distinct, 0};
}

void BtfModelPass::draw(Frame& frame, const glm::mat4& objectToClip, const DrawOptions& options) const {
  if (!samples_) throw Failure(runtimeError("BtfModelPass::draw: no frame was prepared"));
  const VkCommandBuffer cmd = frame.cmd();
  frame.keep(positions_);
  frame.keep(samples_);
  const bool blend = options.alpha && source_->hasAlpha() && path_ == RenderPath::Decode;
  const gpu::BtfModelConstants constants{objectToClip, uint32_t(source_->grid().texels), side_, source_->channels(),
                                         source_->stride(), blend ? source_->channels() : BTFX_NO_ALPHA,
                                         gpuModel_ ? gpuModel_->factorsLo() : 0, gpuModel_ ? gpuModel_->factorsHi() : 0,
                                         gpuModel_ ? gpuModel_->colourSpace() : BTFX_COLOUR_RGB,
                                         glm::vec4(options.tint, 1.0f)};
  if (options.additive && !additivePipeline_)
    additivePipeline_.emplace(Pipeline::graphics(*device_, vertex_, fragment_, graphicsState(*source_, colorFormat_, true), sizeof(gpu::BtfModelConstants)));
  const Pipeline& pipeline = options.additive ? *additivePipeline_ : pipeline_;
  const bool shadowed = options.shadow && options.shadowAtlas;
  const gpu::BtfShadow shadow{shadowed ? *options.shadow : ShadowAtlas::none()};
  const BufferRange lookup = frame.upload(&shadow, sizeof shadow);
  const VkBufferView atlas = shadowed ? options.shadowAtlas : noAtlas_.view();
  pipeline.bind(cmd);
  if (path_ == RenderPath::Decode)
    pipeline.pushBuffers(cmd, {positions_->descriptor(), indexBuffer_.descriptor(), samples_->descriptor(), cache_.view(), atlas,
                               lookup.descriptor()});
  else
    pipeline.pushBuffers(cmd, {positions_->descriptor(), indexBuffer_.descriptor(), gpuModel_->tensors().descriptor(),
                               coefficients_.view(), atlas, lookup.descriptor()});
  pipeline.pushConstants(cmd, constants);
  vkCmdDraw(cmd, uint32_t(indices_.size()), 1, 0, 0);
}

void BtfModelPass::castShadow(Frame& frame, const ShadowCasterPass& casters, const glm::mat4& objectToLightClip,
                              uint32_t casterId, bool closed) const {
  frame.keep(positions_);
  casters.drawBtf(frame.cmd(), positions_->descriptor(), indexBuffer_.descriptor(), uint32_t(indices_.size()), objectToLightClip, casterId,
                  closed);
}

void BtfModelPass::setPositions(std::span<const float> positions) {
  if (positions.size() * sizeof(float) != positions_->size())
    throw Failure(runtimeError("setPositions: the deformed mesh has a different vertex count"));
  positions_ = std::make_shared<Buffer>(makeStorageBuffer<float>(*device_, positions)); // frames in flight keep theirs
}

} // namespace btfx::engine
