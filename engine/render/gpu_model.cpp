#include "engine/render/gpu_model.h"

#include <vector>

#include "format/tucker_terms.h"
#include "engine/vk/device.h"
#include "shaders/layout.h"

namespace btfx::engine {
namespace {

void checkRange(const Device& device, size_t bytes, const char* what) {
  if (bytes > device.properties().limits.maxStorageBufferRange)
    throw Failure(runtimeError(std::string("model too large for one storage buffer: ") + what + " needs " +
                               std::to_string(bytes) + " bytes, the device binds at most " +
                               std::to_string(device.properties().limits.maxStorageBufferRange)));
}

static_assert(uint32_t(format::Method::Svd) == BTFX_METHOD_SVD && uint32_t(format::Method::Tpe3) == BTFX_METHOD_TPE3 &&
                  uint32_t(format::Method::Tpe4) == BTFX_METHOD_TPE4,
              "shaders/layout.h's method constants are format::Method's values");

// n rounded up to the texel rows' alignment.
size_t alignedRow(size_t n) { return (n + BTFX_TEXEL_ROW_ALIGN - 1) / BTFX_TEXEL_ROW_ALIGN * BTFX_TEXEL_ROW_ALIGN; }

} // namespace

GpuModel::GpuModel(const Device& device, const format::Model& model)
    : grid_(model.grid), channels_(model.channels), stride_(model.channels + (model.hasAlpha() ? 1 : 0)),
      polygons_(uint32_t(model.polygonCount())),
      colourSpace_(model.colourSpace == format::ColourSpace::LumChroma ? BTFX_COLOUR_LUM_CHROMA : BTFX_COLOUR_RGB) {
  std::vector<gpu::ModelTensor> table;
  std::vector<int16_t> q;
  std::vector<float> f;
  table.reserve(size_t(polygons_) * stride_);
  // An opaque polygon's alpha: no terms, no DC, the constant 1.
  const format::ModelChannel opaque{};
  for (size_t i = 0; i < size_t(polygons_) * stride_; ++i) {
    const size_t polygon = i / stride_, channel = i % stride_;
    const format::ModelChannel* alpha = channel == channels_ ? model.alphaChannel(polygon) : nullptr;
    const format::ModelChannel& stored =
        channel < channels_ ? model.tensors[polygon * channels_ + channel] : (alpha != nullptr ? *alpha : opaque);
    const format::ModelChannel converted =
        stored.method == format::Method::Tucker ? format::svdFormOfTucker(stored) : format::ModelChannel{};
    const format::ModelChannel& t = stored.method == format::Method::Tucker ? converted : stored;
    const float constant = channel == channels_ && alpha == nullptr ? 1.0f : 0.0f;
    const auto method = uint32_t(t.method);
    if (method > BTFX_METHOD_TPE4)
      throw Failure(runtimeError("GpuModel: unknown compression method " + std::to_string(method)));
    const uint32_t terms = uint32_t(t.terms.terms());
    gpu::ModelTensor e{};
    e.method = method;
    e.terms = terms;
    q.resize(alignedRow(q.size())); // the texel mode starts aligned (layout.h BTFX_TEXEL_ROW_ALIGN)
    e.factorOffset = uint32_t(q.size());
    e.scaleOffset = uint32_t(f.size());
    for (size_t mode = 0; mode < t.terms.q.size(); ++mode) {
      const std::vector<int16_t>& values = t.terms.q[mode];
      if (mode > 0) {
        q.insert(q.end(), values.begin(), values.end());
        continue;
      }
      for (size_t k = 0; k < terms; ++k) { // each term's texel row, padded with zeros
        q.insert(q.end(), values.begin() + ptrdiff_t(k * grid_.texels), values.begin() + ptrdiff_t((k + 1) * grid_.texels));
        q.resize(q.size() + alignedRow(grid_.texels) - grid_.texels, 0);
      }
    }
    f.insert(f.end(), t.terms.alpha.begin(), t.terms.alpha.end());
    for (const auto& s : t.terms.scales) f.insert(f.end(), s.begin(), s.end());
    e.coefficientOffset = uint32_t(coefficientCount_);
    coefficientCount_ += 3 * (size_t(terms) + 1);
    e.constantValue = constant;
    if (t.dc.q.empty()) {
      e.dcOffset = BTFX_NO_DC;
      e.dcScale = 0.0f;
    } else {
      e.dcOffset = uint32_t(q.size());
      e.dcScale = t.dc.scale;
      q.insert(q.end(), t.dc.q.begin(), t.dc.q.end());
    }
    table.push_back(e);
  }
  if (q.empty()) q.push_back(0); // buffers are never empty
  if (f.empty()) f.push_back(0);
  checkRange(device, table.size() * sizeof(gpu::ModelTensor), "the tensor table");
  checkRange(device, f.size() * sizeof(float), "the scales");
  checkRange(device, coefficientCount_ * sizeof(float), "the factored path's coefficients");
  tensors_ = makeStorageBuffer<gpu::ModelTensor>(device, table);
  // lavapipe's maxMemoryAllocationSize (and one heap) is 2 GiB; past it vkAllocateMemory would fail less clearly.
  constexpr size_t kMaxFactorBytes = size_t(2) << 30;
  if (q.size() * sizeof(int16_t) > kMaxFactorBytes)
    throw Failure(runtimeError("model too large: its 16-bit factors need " + std::to_string(q.size() * sizeof(int16_t)) +
                               " bytes, more than the 2 GiB one allocation may hold"));
  quantized_ = Buffer(device, q.size() * sizeof(int16_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                      MemoryUse::Upload);
  quantized_.write(q.data(), q.size() * sizeof(int16_t));
  factorsAddress_ = quantized_.address();
  floats_ = makeStorageBuffer<float>(device, f);
}

} // namespace btfx::engine
