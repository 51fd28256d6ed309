#pragma once
// The compressed model file (`btfx compress` writes it, the engine and `btfx inspect` read it):
// versioned, checksummed, mesh included, every factor array 16-byte aligned inside one payload that the
// engine can map as storage buffers without repacking (no array straddles a 128 MiB boundary, lavapipe's
// maxStorageBufferRange). Byte layout: compress/FORMATS.md.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "compress/base/error.h"
#include "compress/channel_compressor.h"
#include "compress/mesh.h"
#include "compress/packing.h"

namespace btfx::compress {

constexpr uint32_t kModelVersion = 1;
constexpr uint32_t kMaxModelTerms = 4096;             // per channel tensor; far above any rule in use
constexpr uint64_t kStorageWindow = 128ull << 20;     // lavapipe's maxStorageBufferRange
constexpr uint64_t kMaxModelBytes = 64ull << 30;      // readers refuse anything larger

struct ModelChannel {
  Method method = Method::Tpe3;
  QuantizedDc dc;           // q empty when the channel has no DC part
  QuantizedExpansion terms; // dims = packedDims(method, grid)
  uint32_t powerIterations = 0;
  float seconds = 0;          // compression time of this channel tensor
  double residualSquared = 0; // ||A - decode||^2 measured after quantisation
  double targetSquared = 0;   // the stopping rule's bound
};

struct Model {
  Grid grid;
  uint32_t channels = 3;
  float stepDegrees[4] = {30, 30, 30, 30};
  Mesh mesh;
  std::vector<ModelChannel> tensors; // polygon-major: tensors[polygon * channels + channel]
  size_t polygonCount() const { return mesh.triangleCount(); }
};

// Serialises a model (checked: sizes consistent, mesh valid) to bytes.
std::vector<std::byte> encodeModel(const Model& model);
// Writes atomically; Failure(Runtime) on I/O errors.
void writeModel(const std::filesystem::path& path, const Model& model);

// Parses bytes from an untrusted source: every count, offset and size is checked against the buffer
// before use; a truncated, corrupt, wrong-version or hostile input gives an Input error naming `file`
// and the field.
Result<Model> decodeModel(std::span<const std::byte> bytes, const std::string& file = "model");
Result<Model> readModel(const std::filesystem::path& path);

} // namespace btfx::compress
