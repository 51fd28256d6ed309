#include "engine/render/gpu_model.h"

#include <algorithm>
#include <optional>

#include <sys/mman.h>
#include <unistd.h>
#include <vector>

#include "format/colour_terms.h"
#include "format/tucker_terms.h"
#include "engine/vk/device.h"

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

// What the GPU decodes for an entry: its method and terms (a Tucker tensor in its SVD form, format/tucker_terms.h)
// and the mode sizes of its factors.
struct GpuShape {
  uint32_t method = BTFX_METHOD_SVD, terms = 0;
  std::vector<size_t> dims;
};

GpuShape gpuShape(const format::EntryShape& s, const format::Grid& g) {
  if (!s.stored) return {BTFX_METHOD_SVD, 0, {}};
  if (s.method == format::Method::Tucker) return {BTFX_METHOD_SVD, s.ranks[0], format::packedDims(format::Method::Svd, g)};
  if (s.method == format::Method::Colour) return {BTFX_METHOD_TPE3, s.terms, format::packedDims(s.method, g)};
  if (uint32_t(s.method) > BTFX_METHOD_TPE4)
    throw Failure(runtimeError("GpuModel: unknown compression method " + std::to_string(uint32_t(s.method))));
  return {uint32_t(s.method), s.terms, format::packedDims(s.method, g)};
}

// Int16 factor values a tensor takes in the array: its texel rows padded, then the other modes (the DC
// follows them).
size_t factorValues(const GpuShape& s, size_t texels) {
  size_t n = s.terms * alignedRow(texels);
  for (size_t mode = 1; mode < s.dims.size(); ++mode) n += s.terms * s.dims[mode];
  return n;
}

} // namespace

GpuModel::GpuModel(const Device& device, const format::ModelFile& file) : file_(&file) { layOut(device); }

GpuModel::GpuModel(const Device& device, const format::Model& model)
    : owned_(format::ModelFile::fromModel(model)), file_(owned_.get()) {
  layOut(device);
  ensureAll();
  owned_.reset(); // every polygon is on the GPU, none read in place (bytes in memory are not mapped)
  file_ = nullptr;
}

GpuModel::Region::~Region() {
  if (base) munmap(base, bytes);
}

void GpuModel::layOut(const Device& device) {
  const format::Model& info = file_->info();
  grid_ = info.grid;
  channels_ = info.channels;
  stride_ = info.channels + (file_->hasAlpha() ? 1 : 0);
  polygons_ = uint32_t(info.polygonCount());
  colourSpace_ = info.colourSpace == format::ColourSpace::LumChroma ? BTFX_COLOUR_LUM_CHROMA : BTFX_COLOUR_RGB;
  // The file in place: a mapped file, a device that imports host memory, texel rows as the shaders step them.
  const size_t page = size_t(sysconf(_SC_PAGESIZE));
  const size_t importAlign = std::max<size_t>(page, size_t(device.hostImportAlignment()));
  bool inPlace = device.hostImportAlignment() != 0 && file_->mappedBytes() > 0 && alignedRow(grid_.texels) == grid_.texels;
  const size_t tensors = size_t(polygons_) * stride_;
  const auto roundUp = [&](size_t bytes) { return (bytes + importAlign - 1) / importAlign * importAlign; };
  size_t fileBytes = 0, q = 0, f = 0; // the file's bytes in the range; int16 values past them, and floats, so far
  // The table for the file in place or not.
  const auto plan = [&](bool asStored) {
    fileBytes = asStored ? roundUp(file_->mappedBytes()) : 0;
    q = 0, f = 0, coefficientCount_ = 0;
    table_.clear(), placement_.clear();
    table_.reserve(tensors);
    placement_.reserve(tensors);
    const auto anywhere = [&](size_t values) { // room for values in the decoded part
      q = alignedRow(q); // the texel mode starts aligned (layout.h BTFX_TEXEL_ROW_ALIGN)
      const size_t at = fileBytes / 2 + q;
      q += values;
      return uint32_t(at);
    };
    for (size_t i = 0; i < tensors; ++i) {
      const size_t polygon = i / stride_, channel = i % stride_;
      const size_t entry = channel < channels_ ? polygon * channels_ + channel : size_t(polygons_) * channels_ + polygon;
      const format::EntryShape& shape = file_->shape(entry);
      const bool colour = shape.method == format::Method::Colour && shape.stored;
      // A colour-mode polygon's channels are tpe3 tensors on the factors of its channel 0 entry
      // (format/colour_terms.h), each with its own coefficients and DC.
      const size_t owner = colour ? polygon * channels_ : entry;
      const GpuShape s = gpuShape(file_->shape(owner), grid_);
      const format::EntryPlacement where = file_->placement(owner), dcWhere = file_->placement(entry);
      // (A colour-mode polygon's factors are decoded: each channel's coefficients need its colour vectors.)
      Placement at{asStored && where.factorsAsStored && !colour, asStored && dcWhere.dcAsStored};
      gpu::ModelTensor e{};
      e.method = s.method;
      e.terms = s.terms;
      if (colour && channel > 0) e.factorOffset = table_[i - channel].factorOffset;
      else e.factorOffset = at.factorsAsStored ? uint32_t(where.factors / 2) : anywhere(factorValues(s, grid_.texels));
      e.scaleOffset = uint32_t(f);
      f += size_t(s.terms) * (colour ? 4 : 1 + s.dims.size()); // alphas, then a scale per term and mode (colour: not its colour mode)
      e.coefficientOffset = uint32_t(coefficientCount_);
      coefficientCount_ += size_t(e.terms) + 1;
      e.constantValue = channel == channels_ && !shape.stored ? 1.0f : 0.0f; // an opaque polygon's alpha
      e.dcOffset = !shape.stored || !shape.dc ? BTFX_NO_DC : at.dcAsStored ? uint32_t(dcWhere.dc / 2) : anywhere(grid_.textures());
      table_.push_back(e);
      placement_.push_back(at);
    }
  };
  // lavapipe's maxMemoryAllocationSize (and one heap) is 2 GiB; past it vkAllocateMemory would fail less clearly.
  constexpr size_t kMaxFactorBytes = size_t(2) << 30;
  const auto decodedBytes = [&] { return roundUp(std::max<size_t>(q, 1) * sizeof(int16_t)); };
  plan(inPlace);
  if (inPlace && fileBytes + decodedBytes() > kMaxFactorBytes) plan(inPlace = false); // a file past the range: copied
  f = std::max<size_t>(f, 1); // buffers are never empty
  checkRange(device, table_.size() * sizeof(gpu::ModelTensor), "the tensor table");
  checkRange(device, f * sizeof(float), "the scales");
  if (fileBytes + decodedBytes() > kMaxFactorBytes)
    throw Failure(runtimeError("model too large: its 16-bit factors need " + std::to_string(fileBytes + decodedBytes()) +
                               " bytes, more than the 2 GiB one allocation may hold"));
  // Until a polygon is resident its tensors decode to their constant: no terms, no DC.
  std::vector<gpu::ModelTensor> empty = table_;
  for (gpu::ModelTensor& e : empty) e.terms = 0, e.dcOffset = BTFX_NO_DC, e.dcScale = 0;
  tensors_ = makeStorageBuffer<gpu::ModelTensor>(device, empty);
  floats_ = Buffer(device, f * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload);
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  if (inPlace) {
    // One range: reserved, then the file mapped over its start and anonymous memory after it.
    void* base = mmap(nullptr, fileBytes + decodedBytes(), PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (base == MAP_FAILED) throw Failure(runtimeError("cannot reserve address space for the model's factors"));
    region_.base = base, region_.bytes = fileBytes + decodedBytes(), region_.fileBytes = fileBytes;
    auto* decoded = static_cast<std::byte*>(base) + fileBytes;
    if (!file_->mapInto(base) || mmap(decoded, decodedBytes(), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0) != decoded)
      throw Failure(inputError(file_->file(), {}, "cannot map the model's factors"));
    quantized_ = Buffer::importHost(device, base, region_.bytes, usage);
  } else {
    quantized_ = Buffer(device, std::max<size_t>(q, 1) * sizeof(int16_t), usage, MemoryUse::Upload);
  }
  factorsAddress_ = quantized_.address();
  resident_.assign(polygons_, 0);
}

void GpuModel::ensure(std::span<const uint32_t> polygons) {
  for (const uint32_t p : polygons)
    if (p < polygons_ && !resident_[p]) upload(p);
}

void GpuModel::ensureAll() {
  for (uint32_t p = 0; p < polygons_; ++p)
    if (!resident_[p]) upload(p);
}

void GpuModel::upload(uint32_t polygon) {
  file_->check(polygon).take();
  const std::span<int16_t> out = quantized_.view<int16_t>();
  const std::span<float> floats = floats_.view<float>();
  const size_t pad = alignedRow(grid_.texels) - grid_.texels;
  const size_t entries = size_t(polygons_) * channels_;
  std::vector<std::optional<format::ModelChannel>> colour(channels_); // channel 0 holds a colour-mode polygon's terms
  for (size_t channel = 0; channel < stride_; ++channel) {
    const size_t i = size_t(polygon) * stride_ + channel;
    const size_t entry = channel < channels_ ? polygon * channels_ + channel : entries + polygon;
    const Placement at = placement_[i];
    std::optional<format::ModelChannel> stored = file_->entry(entry, {!at.factorsAsStored, !at.dcAsStored}).take();
    gpu::ModelTensor e = table_[i];
    if (stored) {
      const bool isColour = stored->method == format::Method::Colour;
      if (stored->method == format::Method::Tucker) stored = format::svdFormOfTucker(*stored);
      const format::ModelChannel& t = *stored;
      const format::ModelChannel& owner = isColour && channel > 0 ? *colour[0] : t;
      float* f = floats.data() + e.scaleOffset;
      if (isColour) {
        const std::vector<float> alphas = format::colourChannelAlphas(owner, channel);
        f = std::copy(alphas.begin(), alphas.end(), f);
        for (size_t mode = 0; mode < 3; ++mode) f = std::copy(owner.terms.scales[mode].begin(), owner.terms.scales[mode].end(), f);
      } else {
        f = std::copy(t.terms.alpha.begin(), t.terms.alpha.end(), f);
        for (const auto& scale : t.terms.scales) f = std::copy(scale.begin(), scale.end(), f);
      }
      residentBytes_ += size_t(f - (floats.data() + e.scaleOffset)) * sizeof(float);
      if (!isColour || channel == 0) { // not a colour-mode channel sharing channel 0's factors
        residentBytes_ += factorValues(GpuShape{e.method, e.terms, t.terms.dims}, grid_.texels) * sizeof(int16_t);
        if (!at.factorsAsStored) {
          int16_t* to = out.data() + e.factorOffset;
          for (size_t mode = 0; mode < t.terms.q.size(); ++mode) {
            const std::vector<int16_t>& q = t.terms.q[mode];
            if (mode > 0) {
              to = std::copy(q.begin(), q.end(), to);
              continue;
            }
            for (size_t k = 0; k < t.terms.terms(); ++k) { // each term's texel row, then its padding
              to = std::copy_n(q.begin() + ptrdiff_t(k * grid_.texels), grid_.texels, to);
              to = std::fill_n(to, pad, int16_t(0));
            }
          }
        }
      }
      if (e.dcOffset != BTFX_NO_DC) {
        residentBytes_ += grid_.textures() * sizeof(int16_t);
        if (!at.dcAsStored) std::copy(t.dc.q.begin(), t.dc.q.end(), out.begin() + ptrdiff_t(e.dcOffset));
      }
      e.dcScale = e.dcOffset == BTFX_NO_DC ? 0.0f : t.dc.scale;
      if (channel < channels_) colour[channel] = std::move(stored);
    }
    tensors_.write(&e, sizeof e, i * sizeof e); // last: the tensor is whole before its table entry says so
  }
  file_->release(polygon); // what the reader's own mapping read is checked or copied (the GPU reads its own)
  resident_[polygon] = 1;
  ++residentCount_;
}

} // namespace btfx::engine
