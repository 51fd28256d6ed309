#include "engine/gpu_model.h"

#include <bit>
#include <vector>

#include "compress/expansion.h"
#include "compress/quantize.h"
#include "engine/device.h"
#include "shaders/layout.h"

namespace btfx::engine {
namespace {

void checkRange(const Device& device, size_t bytes, const char* what) {
  if (bytes > device.properties().limits.maxStorageBufferRange)
    throw Failure(runtimeError(std::string("model too large for one storage buffer: ") + what + " needs " +
                               std::to_string(bytes) + " bytes, the device binds at most " +
                               std::to_string(device.properties().limits.maxStorageBufferRange)));
}

// A Tucker tensor (compress/tucker.h) as the engine's form, a texel basis times per-texture coefficients:
// the r0 texel basis vectors U0 as terms, with coefficient c_k0(v, l) = sum G[k0][k1][k2] U1[v][k1] U2[l][k2]
// for every texture, re-quantised to 16 bits per vector. Both render paths then draw it as an SVD
// tensor; the GPU copy holds r0 x textures coefficients instead of the small core and bases.
compress::ModelChannel svdFormOfTucker(const compress::ModelChannel& channel) {
  const compress::QuantizedTucker& t = channel.tucker;
  compress::ModelChannel out;
  out.method = compress::Method::Svd;
  out.dc = channel.dc;
  if (t.coreSize() == 0) {
    out.terms.dims = {t.dims.empty() ? 0 : t.dims[0], t.dims.size() > 2 ? t.dims[1] * t.dims[2] : 0};
    return out;
  }
  const size_t r0 = t.ranks[0], r1 = t.ranks[1], r2 = t.ranks[2], n0 = t.dims[0], n1 = t.dims[1], n2 = t.dims[2];
  auto basis = [&](size_t m, size_t k, size_t i) { return double(t.scales[m][k]) * t.q[m][k * t.dims[m] + i] / compress::kQuantMax; };
  compress::Expansion e({n0, n1 * n2});
  std::vector<double> u0(n0), c(n1 * n2), g2(r1 * n2);
  for (size_t k0 = 0; k0 < r0; ++k0) {
    const double coreScale = double(t.coreScales[k0]) / compress::kQuantMax;
    for (size_t k1 = 0; k1 < r1; ++k1) // (G[k0] U2^T)[k1][l]
      for (size_t l = 0; l < n2; ++l) {
        double sum = 0;
        for (size_t k2 = 0; k2 < r2; ++k2) sum += double(t.core[(k0 * r1 + k1) * r2 + k2]) * basis(2, k2, l);
        g2[k1 * n2 + l] = coreScale * sum;
      }
    for (size_t v = 0; v < n1; ++v)
      for (size_t l = 0; l < n2; ++l) {
        double sum = 0;
        for (size_t k1 = 0; k1 < r1; ++k1) sum += basis(1, k1, v) * g2[k1 * n2 + l];
        c[v * n2 + l] = sum;
      }
    for (size_t i = 0; i < n0; ++i) u0[i] = basis(0, k0, i);
    const std::vector<double> vectors[2] = {u0, c};
    e.append(1.0, vectors);
  }
  out.terms = compress::quantize(e);
  return out;
}

} // namespace

GpuModel::GpuModel(const Device& device, const compress::Model& model)
    : grid_(model.grid), channels_(model.channels), stride_(model.channels + (model.hasAlpha() ? 1 : 0)),
      polygons_(uint32_t(model.polygonCount())),
      colourSpace_(model.colourSpace == compress::ColourSpace::LumChroma ? BTFX_COLOUR_LUM_CHROMA : BTFX_COLOUR_RGB) {
  std::vector<gpu::ModelTensor> table;
  std::vector<int16_t> q;
  std::vector<float> f;
  table.reserve(size_t(polygons_) * stride_);
  // An opaque polygon's alpha: no terms, no DC, the constant 1.
  const compress::ModelChannel opaque{};
  for (size_t i = 0; i < size_t(polygons_) * stride_; ++i) {
    const size_t polygon = i / stride_, channel = i % stride_;
    const compress::ModelChannel* alpha = channel == channels_ ? model.alphaChannel(polygon) : nullptr;
    const compress::ModelChannel& stored =
        channel < channels_ ? model.tensors[polygon * channels_ + channel] : (alpha != nullptr ? *alpha : opaque);
    const compress::ModelChannel converted =
        stored.method == compress::Method::Tucker ? svdFormOfTucker(stored) : compress::ModelChannel{};
    const compress::ModelChannel& t = stored.method == compress::Method::Tucker ? converted : stored;
    const float constant = channel == channels_ && alpha == nullptr ? 1.0f : 0.0f;
    const auto method = uint32_t(t.method);
    if (method > 2) throw Failure(runtimeError("GpuModel: unknown compression method " + std::to_string(method)));
    const uint32_t terms = uint32_t(t.terms.terms());
    gpu::ModelTensor e{};
    e.header = {method, terms, uint32_t(q.size()), uint32_t(f.size())};
    for (const auto& mode : t.terms.q) q.insert(q.end(), mode.begin(), mode.end());
    f.insert(f.end(), t.terms.alpha.begin(), t.terms.alpha.end());
    for (const auto& s : t.terms.scales) f.insert(f.end(), s.begin(), s.end());
    const auto coefficients = uint32_t(coefficientCount_);
    coefficientCount_ += 3 * (size_t(terms) + 1);
    if (t.dc.q.empty()) {
      e.dc = {BTFX_NO_DC, 0, coefficients, std::bit_cast<uint32_t>(constant)};
    } else {
      e.dc = {uint32_t(q.size()), std::bit_cast<uint32_t>(t.dc.scale), coefficients, std::bit_cast<uint32_t>(constant)};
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
