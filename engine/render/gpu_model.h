#pragma once
// A compressed model's numbers on the GPU: a table of channel tensors, one int16 array (factors, DC) and
// one float array (alpha, scales), each array element for element as the model file stores it
// (format/FORMATS.md), so decode_model.comp.glsl unpacks 16-bit values itself. The int16 array, the
// bulk of a model, is reached by buffer device address, not a descriptor, so it may exceed lavapipe's
// 128 MiB maxStorageBufferRange (up to its 2 GiB allocation limit); the table and the floats are bound.
//
// Load only what a frame needs: the layout of every tensor is made from the file's table, and a polygon
// becomes readable only when ensure() first asks for it (its checksum checked, its scales copied, what the
// file does not hold as the shaders read it decoded and written). Until then its tensors have no terms and
// no DC: they decode to 0 (an opaque alpha to 1), so a pass that reads every tensor (the factored path)
// stays defined.
//
// Where the device imports host memory (VK_EXT_external_memory_host; lavapipe does) the int16 array is one
// address range: the mapped model file, read in place (16-bit uncoded factors and dense DCs: most models),
// followed by anonymous memory for what must be decoded (fewer bits, zstd, Tucker, factored DCs). Nothing of
// a polygon is copied that the file already holds, and what a frame never draws is never read.
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "format/model_file.h"
#include "engine/vk/buffer.h"
#include "shaders/layout.h"

namespace btfx::engine {

class Device;

class GpuModel {
public:
  // Lays out every tensor of `file` (which must outlive this) and uploads none. Throws Failure(Runtime)
  // if an array exceeds the device's limits or a tensor's method is unknown.
  GpuModel(const Device& device, const format::ModelFile& file);
  // A model in memory, every polygon uploaded at once (tests, benchmarks).
  GpuModel(const Device& device, const format::Model& model);

  // Uploads the polygons not yet on the GPU, from host to the buffers: call it before recording work that
  // reads them. Throws Failure(Input) naming the file if a polygon's arrays are corrupt.
  void ensure(std::span<const uint32_t> polygons);
  void ensureAll();
  size_t residentPolygons() const { return residentCount_; }
  bool resident(uint32_t polygon) const { return resident_[polygon] != 0; }

  const Buffer& tensors() const { return tensors_; }
  // Device address of the int16 array, split into the two words the shaders' push constants hold.
  uint32_t factorsLo() const { return uint32_t(factorsAddress_); }
  uint32_t factorsHi() const { return uint32_t(factorsAddress_ >> 32); }
  const Buffer& floats() const { return floats_; }
  const format::Grid& grid() const { return grid_; }
  uint32_t channels() const { return channels_; } // colour channels
  // Tensors per polygon: the colour channels, then alpha when the model has it (layout.h ModelTensor).
  uint32_t stride() const { return stride_; }
  bool hasAlpha() const { return stride_ > channels_; }
  // BTFX_COLOUR_RGB or BTFX_COLOUR_LUM_CHROMA (layout.h): what the colour tensors hold.
  uint32_t colourSpace() const { return colourSpace_; }
  uint32_t polygons() const { return polygons_; }
  // RGBA texels the factored path's coefficient buffer needs: K + 1 per channel tensor (layout.h).
  size_t coefficientCount() const { return coefficientCount_; }
  // Bytes of the buffers as laid out (what a model every polygon of which is drawn takes; with the file read
  // in place, the file's bytes count).
  VkDeviceSize bytes() const { return tensors_.size() + quantized_.size() + floats_.size(); }
  // Bytes the GPU can read now: the table, and the factors, DCs and floats of the resident polygons.
  VkDeviceSize residentBytes() const { return tensors_.size() + residentBytes_; }
  // Whether the int16 array reads the mapped file in place.
  bool inPlace() const { return region_.bytes > 0; }

private:
  void layOut(const Device& device);
  void upload(uint32_t polygon);

  // The int16 array's address range when it reads the file in place: the file mapped, then anonymous memory.
  struct Region {
    void* base = nullptr;
    size_t bytes = 0, fileBytes = 0;
    Region() = default;
    Region(Region&& o) noexcept : base(std::exchange(o.base, nullptr)), bytes(std::exchange(o.bytes, 0)), fileBytes(o.fileBytes) {}
    Region& operator=(Region&&) = delete;
    ~Region();
  };
  struct Placement {
    bool factorsAsStored = false, dcAsStored = false;
  };

  std::unique_ptr<format::ModelFile> owned_; // a model in memory, encoded
  const format::ModelFile* file_ = nullptr;
  format::Grid grid_;
  uint32_t channels_ = 0, stride_ = 0, polygons_ = 0, colourSpace_ = 0;
  size_t coefficientCount_ = 0;
  std::vector<gpu::ModelTensor> table_; // every tensor as it is once resident
  std::vector<Placement> placement_;    // per tensor
  std::vector<uint8_t> resident_;
  size_t residentCount_ = 0;
  VkDeviceSize residentBytes_ = 0;
  VkDeviceAddress factorsAddress_ = 0;
  Region region_; // before the buffers: unmapped after them
  Buffer tensors_, quantized_, floats_;
};

} // namespace btfx::engine
