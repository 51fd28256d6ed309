#pragma once
// The compressed model file (`btfx compress` writes it, the engine and `btfx inspect` read it):
// versioned, checksummed, mesh included, every factor array 16-byte aligned inside one payload, none
// straddling a 128 MiB boundary (lavapipe's maxStorageBufferRange): 16-bit arrays can be bound as storage
// buffers as they lie, codes of fewer bits are unpacked at load. Byte layout: format/FORMATS.md.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "base/error.h"
#include "format/grid.h"
#include "format/mesh.h"
#include "format/quantized.h"

namespace btfx::format {

constexpr uint32_t kModelVersion = 5; // 5: per-polygon checksums (read what a frame needs); 4: factored DC; 3: no timing in the file (reproducible bytes); 2: elevation starts, presence, alpha, tucker
constexpr uint32_t kOldestModelVersion = 2; // still read
constexpr uint32_t kMaxModelTerms = 4096;             // per channel tensor; far above any rule in use
constexpr uint64_t kStorageWindow = 128ull << 20;     // lavapipe's maxStorageBufferRange
constexpr uint64_t kMaxModelBytes = 64ull << 30;      // readers refuse anything larger

struct ModelChannel {
  Method method = Method::Tpe3;
  QuantizedDc dc;           // q empty when the channel has no DC part
  QuantizedExpansion terms; // dims = packedDims(method, grid); no terms for tucker
  QuantizedTucker tucker;   // method tucker only (FORMATS.md: core and bases)
  uint32_t powerIterations = 0;
  double residualSquared = 0; // ||A - decode||^2 measured after quantisation
  double targetSquared = 0;   // the stopping rule's bound
  // Power searches that stopped at the iteration cap (counted, never hidden). Not stored: 0 in a model
  // read from a file (`btfx compress` and `btfx bench report` report it as they compress).
  uint32_t nonConverged = 0;
};

struct Model {
  Grid grid;
  uint32_t channels = 3;
  // What the three colour channels hold (colour_space.h): RGB, or lum/chroma that decoding turns back.
  ColourSpace colourSpace = ColourSpace::Rgb;
  float stepDegrees[4] = {30, 30, 30, 30}; // intervals: view theta (azimuth), view phi, light theta, light phi
  float viewElevationStartDeg = 0;         // elevation of view phi index 0 (the database's)
  float lightElevationStartDeg = -60;      // elevation of light phi index 0
  Mesh mesh;
  std::vector<ModelChannel> tensors; // polygon-major: tensors[polygon * channels + channel]
  // Which (polygon, texture) were captured: bit (t % 32) of presence[polygon * presenceWords() + t / 32].
  // Empty means every texture is present (what encodeModel then writes). A missing texture's decoded
  // samples mean nothing: the engine drops them and renormalises the remaining blend weights.
  std::vector<uint32_t> presence;
  // Alpha (paper 5.2): empty when the model has none, else one entry per polygon, nullopt for a polygon
  // that is opaque everywhere. An alpha channel decodes like a colour channel (decodeModelChannel, the
  // same factor layout and methods) to alpha in [0, 1] per texel and texture.
  std::vector<std::optional<ModelChannel>> alpha;
  // Beyond the paper: every entry's factor block zstd-coded in the file (lossless; readers decode it at
  // load, entry by entry). Set by a reader when the file's entries are coded.
  bool entropyCoded = false;

  size_t polygonCount() const { return mesh.triangleCount(); }
  size_t presenceWords() const { return (grid.textures() + 31) / 32; }
  bool present(size_t polygon, size_t texture) const {
    return presence.empty() || (presence[polygon * presenceWords() + texture / 32] >> (texture % 32) & 1u);
  }
  // The polygon's presence words (presenceWords() of them); empty span when every texture is present.
  std::span<const uint32_t> presenceOf(size_t polygon) const {
    if (presence.empty()) return {};
    return std::span<const uint32_t>(presence).subspan(polygon * presenceWords(), presenceWords());
  }
  bool hasAlpha() const { return !alpha.empty(); }
  // The polygon's alpha channel, or nullptr where the polygon is opaque (alpha 1 everywhere).
  const ModelChannel* alphaChannel(size_t polygon) const {
    return alpha.empty() || !alpha[polygon] ? nullptr : &*alpha[polygon];
  }
};

// Presence words of one polygon from per-texture flags (1 = captured), as Model::presence holds them.
std::vector<uint32_t> presenceBits(std::span<const uint8_t> present);

// Bytes of an entry's factor block in a file: uncoded, or zstd-coded as a coded model (Model::entropyCoded)
// stores it, the u32 size and the frame; 0 for an entry without factors.
size_t factorBlockBytes(const ModelChannel& channel, bool coded);

// Serialises a model (checked: sizes consistent, mesh valid) to bytes.
std::vector<std::byte> encodeModel(const Model& model);
// The same, with the factor blocks zstd-coded or not whatever model.entropyCoded says.
std::vector<std::byte> encodeModel(const Model& model, bool entropyCoded);
// Writes atomically; Failure(Runtime) on I/O errors.
void writeModel(const std::filesystem::path& path, const Model& model);

// Parses bytes from an untrusted source: every count, offset and size is checked against the buffer
// before use; a truncated, corrupt, wrong-version or hostile input gives an Input error naming `file`
// and the field. Both decode every polygon (format::ModelFile, model_file.h, reads them one at a time).
Result<Model> decodeModel(std::span<const std::byte> bytes, const std::string& file = "model");
Result<Model> readModel(const std::filesystem::path& path);

} // namespace btfx::format
