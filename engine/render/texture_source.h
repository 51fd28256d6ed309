#pragma once
// Where the decode path's textures come from: a compressed model decoded on the GPU (ModelTextureSource)
// or a raw BTF database read on demand (DatabaseTextureSource, database_source.h). Both fill texture-cache
// slots (RGBA texels in camera codes, shaders/layout.h) with exactly the textures a frame requests, so
// one fragment pass draws them all and their pictures can be compared image to image.
#include <cstdint>
#include <memory>
#include <span>

#include "format/mesh.h"
#include "format/model_file.h"
#include "format/model_format.h"
#include "format/grid.h"
#include "engine/vk/buffer.h"
#include "engine/vk/frame_context.h"
#include "engine/render/gpu_model.h"
#include "engine/render/model_decode_pass.h"
#include "shaders/layout.h"

namespace btfx::engine {

class Device;

class TextureSource {
public:
  virtual ~TextureSource() = default;
  virtual const format::Mesh& mesh() const = 0;
  virtual const format::Grid& grid() const = 0;
  virtual uint32_t channels() const = 0; // colour channels
  // Whether textures carry alpha (paper 5.2), filled into each slot after the colour channels.
  virtual bool hasAlpha() const = 0;
  uint32_t stride() const { return channels() + (hasAlpha() ? 1 : 0); }
  // Sampling intervals: view theta, view phi, light theta, light phi (degrees).
  virtual std::array<double, 4> stepDegrees() const = 0;
  // The lattice's first elevations (phi index 0) for views and for lights (degrees).
  virtual std::array<double, 2> elevationStarts() const = 0;
  // Whether texture (view * lights + light) of the polygon was captured; hasMissing() false: all were.
  virtual bool hasMissing() const = 0;
  virtual bool present(uint32_t polygon, uint32_t texture) = 0;
  // Called before a frame is planned with the triangles it can show (empty: all): a source whose presence
  // flags are read from a file reads those polygons' now, several at once.
  virtual void willPlan(std::span<const uint8_t> visible) { (void)visible; }
  // Records into frame.cmd() what fills the requested slots of `cache`, with its writes finished at the
  // compute or transfer stage; what the GPU reads for it (the requests, staged texels) lives in the
  // frame's upload ring, so frames in flight never share it.
  virtual void record(Frame& frame, std::span<const gpu::DecodeRequest> requests, const TexelBuffer& cache) = 0;
  // The factors on the GPU, for the factored path; null for a source that has none.
  virtual const GpuModel* gpuModel() const { return nullptr; }
  virtual GpuModel* gpuModel() { return nullptr; }
};

// A compressed model: its numbers on the GPU, decoded per request by the compute pass. A model file is read
// polygon by polygon as frames first request them (GpuModel::ensure), so a frame loads only what it draws.
class ModelTextureSource final : public TextureSource {
public:
  // A model file (format::ModelFile::open), read as frames need it.
  ModelTextureSource(const Device& device, std::unique_ptr<format::ModelFile> file);
  // A model in memory, uploaded whole.
  ModelTextureSource(const Device& device, const format::Model& model);
  const format::Mesh& mesh() const override { return info_->mesh; }
  const format::Grid& grid() const override { return info_->grid; }
  uint32_t channels() const override { return info_->channels; }
  bool hasAlpha() const override { return gpuModel_.hasAlpha(); }
  std::array<double, 4> stepDegrees() const override;
  std::array<double, 2> elevationStarts() const override {
    return {info_->viewElevationStartDeg, info_->lightElevationStartDeg};
  }
  bool hasMissing() const override { return !info_->presence.empty(); }
  bool present(uint32_t polygon, uint32_t texture) override { return info_->present(polygon, texture); }
  void record(Frame& frame, std::span<const gpu::DecodeRequest> requests, const TexelBuffer& cache) override;
  const GpuModel* gpuModel() const override { return &gpuModel_; }
  GpuModel* gpuModel() override { return &gpuModel_; }
  // The file read from, null for a model in memory.
  const format::ModelFile* file() const { return file_.get(); }

private:
  std::unique_ptr<format::ModelFile> file_;
  std::unique_ptr<format::Model> info_owned_; // a model in memory: its header, mesh and presence
  const format::Model* info_;
  GpuModel gpuModel_;
  ModelDecodePass decode_;
};

} // namespace btfx::engine
