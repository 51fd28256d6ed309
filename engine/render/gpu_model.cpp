#include "engine/render/gpu_model.h"

#include <algorithm>
#include <vector>

#include "format/colour_terms.h"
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

// The tensors the GPU decodes, [polygon * stride + channel]: the stored ones, or an opaque polygon's
// alpha (no terms, no DC, the constant 1). Tucker tensors are turned into their SVD form once, into
// `converted`, which the result points into.
std::vector<const format::ModelChannel*> gpuTensors(const format::Model& model, size_t stride,
                                                    std::vector<format::ModelChannel>& converted) {
  static const format::ModelChannel opaque{};
  std::vector<const format::ModelChannel*> out(model.polygonCount() * stride);
  size_t tucker = 0;
  for (const format::ModelChannel& t : model.tensors) tucker += t.method == format::Method::Tucker;
  for (const std::optional<format::ModelChannel>& a : model.alpha) tucker += a && a->method == format::Method::Tucker;
  converted.reserve(tucker); // exactly: no reallocation moves what `out` points at
  for (size_t i = 0; i < out.size(); ++i) {
    const size_t polygon = i / stride, channel = i % stride;
    const format::ModelChannel* alpha = channel == model.channels ? model.alphaChannel(polygon) : nullptr;
    const format::ModelChannel& stored =
        channel < model.channels ? model.tensors[polygon * model.channels + channel] : (alpha != nullptr ? *alpha : opaque);
    out[i] = stored.method == format::Method::Tucker ? &converted.emplace_back(format::svdFormOfTucker(stored)) : &stored;
  }
  return out;
}

// Int16 factor values a tensor takes in the array: its texel rows padded, then the other modes (the DC
// follows them).
size_t factorValues(const format::ModelChannel& t, size_t texels) {
  size_t n = t.terms.terms() * alignedRow(texels);
  for (size_t mode = 1; mode < t.terms.q.size(); ++mode) n += t.terms.q[mode].size();
  return n;
}

} // namespace

GpuModel::GpuModel(const Device& device, const format::Model& model)
    : grid_(model.grid), channels_(model.channels), stride_(model.channels + (model.hasAlpha() ? 1 : 0)),
      polygons_(uint32_t(model.polygonCount())),
      colourSpace_(model.colourSpace == format::ColourSpace::LumChroma ? BTFX_COLOUR_LUM_CHROMA : BTFX_COLOUR_RGB) {
  const size_t tensors = size_t(polygons_) * stride_;
  std::vector<format::ModelChannel> converted;
  const std::vector<const format::ModelChannel*> sources = gpuTensors(model, stride_, converted);
  // First the layout: the table, the floats and the int16 array's size.
  std::vector<gpu::ModelTensor> table;
  std::vector<float> f;
  table.reserve(tensors);
  size_t q = 0; // int16 values so far
  for (size_t i = 0; i < tensors; ++i) {
    const size_t polygon = i / stride_, channel = i % stride_;
    const format::ModelChannel& t = *sources[i];
    const float constant = channel == channels_ && model.alphaChannel(polygon) == nullptr ? 1.0f : 0.0f;
    const auto method = uint32_t(t.method);
    const bool colour = t.method == format::Method::Colour;
    if (method > BTFX_METHOD_TPE4 && !colour)
      throw Failure(runtimeError("GpuModel: unknown compression method " + std::to_string(method)));
    // A colour-mode polygon's channels are tpe3 tensors on the factors of its channel 0 entry
    // (format/colour_terms.h), each with its own coefficients and DC.
    const format::ModelChannel& owner = colour ? *sources[i - channel] : t;
    gpu::ModelTensor e{};
    e.method = colour ? BTFX_METHOD_TPE3 : method;
    e.terms = uint32_t(owner.terms.terms());
    if (colour && channel > 0) {
      e.factorOffset = table[i - channel].factorOffset;
    } else {
      q = alignedRow(q); // the texel mode starts aligned (layout.h BTFX_TEXEL_ROW_ALIGN)
      e.factorOffset = uint32_t(q);
      q += factorValues(t, grid_.texels);
    }
    e.scaleOffset = uint32_t(f.size());
    if (colour) {
      const std::vector<float> alphas = format::colourChannelAlphas(owner, channel);
      f.insert(f.end(), alphas.begin(), alphas.end());
      for (size_t mode = 0; mode < 3; ++mode) f.insert(f.end(), owner.terms.scales[mode].begin(), owner.terms.scales[mode].end());
    } else {
      f.insert(f.end(), t.terms.alpha.begin(), t.terms.alpha.end());
      for (const auto& scale : t.terms.scales) f.insert(f.end(), scale.begin(), scale.end());
    }
    e.coefficientOffset = uint32_t(coefficientCount_);
    coefficientCount_ += 3 * (size_t(e.terms) + 1);
    e.constantValue = constant;
    e.dcOffset = t.dc.q.empty() ? BTFX_NO_DC : uint32_t(q);
    e.dcScale = t.dc.q.empty() ? 0.0f : t.dc.scale;
    q += t.dc.q.size();
    table.push_back(e);
  }
  q = std::max<size_t>(q, 1); // buffers are never empty
  if (f.empty()) f.push_back(0);
  checkRange(device, table.size() * sizeof(gpu::ModelTensor), "the tensor table");
  checkRange(device, f.size() * sizeof(float), "the scales");
  checkRange(device, coefficientCount_ * sizeof(float), "the factored path's coefficients");
  // lavapipe's maxMemoryAllocationSize (and one heap) is 2 GiB; past it vkAllocateMemory would fail less clearly.
  constexpr size_t kMaxFactorBytes = size_t(2) << 30;
  if (q * sizeof(int16_t) > kMaxFactorBytes)
    throw Failure(runtimeError("model too large: its 16-bit factors need " + std::to_string(q * sizeof(int16_t)) +
                               " bytes, more than the 2 GiB one allocation may hold"));
  tensors_ = makeStorageBuffer<gpu::ModelTensor>(device, table);
  floats_ = makeStorageBuffer<float>(device, f);

  // Then the int16 values, written straight into the mapped buffer (no copy of the bulk of the model).
  quantized_ = Buffer(device, q * sizeof(int16_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                      MemoryUse::Upload);
  const std::span<int16_t> out = quantized_.view<int16_t>();
  const size_t pad = alignedRow(grid_.texels) - grid_.texels;
  size_t written = 0; // values before this one are written (the gaps that align a tensor are zeroed)
  for (size_t i = 0; i < tensors; ++i) {
    const format::ModelChannel& t = *sources[i];
    if (t.method != format::Method::Colour || i % stride_ == 0) { // not a colour-mode channel sharing channel 0's factors
      std::fill(out.begin() + ptrdiff_t(written), out.begin() + ptrdiff_t(table[i].factorOffset), int16_t(0));
      int16_t* at = out.data() + table[i].factorOffset;
      for (size_t mode = 0; mode < t.terms.q.size(); ++mode) {
        const std::vector<int16_t>& values = t.terms.q[mode];
        if (mode > 0) {
          at = std::copy(values.begin(), values.end(), at);
          continue;
        }
        for (size_t k = 0; k < t.terms.terms(); ++k) { // each term's texel row, then its padding
          at = std::copy_n(values.begin() + ptrdiff_t(k * grid_.texels), grid_.texels, at);
          at = std::fill_n(at, pad, int16_t(0));
        }
      }
      written = size_t(at - out.data());
    }
    if (!t.dc.q.empty()) written = size_t(std::copy(t.dc.q.begin(), t.dc.q.end(), out.begin() + ptrdiff_t(table[i].dcOffset)) - out.begin());
  }
  std::fill(out.begin() + ptrdiff_t(written), out.end(), int16_t(0)); // an empty model's one value
  factorsAddress_ = quantized_.address();
}

} // namespace btfx::engine
