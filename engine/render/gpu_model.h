#pragma once
// A compressed model's numbers on the GPU: a table of channel tensors, one int16 array (factors, DC) and
// one float array (alpha, scales), each array element for element as the model file stores it
// (format/FORMATS.md), so decode_model.comp.glsl unpacks 16-bit values itself. The int16 array, the
// bulk of a model, is reached by buffer device address, not a descriptor, so it may exceed lavapipe's
// 128 MiB maxStorageBufferRange (up to its 2 GiB allocation limit); the table and the floats are bound.
// Today the arrays are gathered from a decoded format::Model; mapping the file's payload directly
// needs format/model_format to expose its array offsets.
#include <cstdint>

#include "format/model_format.h"
#include "engine/vk/buffer.h"

namespace btfx::engine {

class Device;

class GpuModel {
public:
  // Throws Failure(Runtime) if an array exceeds the device's maxStorageBufferRange (split models are
  // future work) or a tensor's method is unknown.
  GpuModel(const Device& device, const format::Model& model);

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
  // Floats the factored path's coefficient buffer needs: 3 (K + 1) per channel tensor (layout.h).
  size_t coefficientCount() const { return coefficientCount_; }
  VkDeviceSize bytes() const { return tensors_.size() + quantized_.size() + floats_.size(); }

private:
  format::Grid grid_;
  uint32_t channels_ = 0, stride_ = 0, polygons_ = 0, colourSpace_ = 0;
  size_t coefficientCount_ = 0;
  VkDeviceAddress factorsAddress_ = 0;
  Buffer tensors_, quantized_, floats_;
};

} // namespace btfx::engine
