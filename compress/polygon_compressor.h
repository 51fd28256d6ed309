#pragma once
// Compression of whole polygons (every colour channel separately, as the paper's per-term sizes
// assume) and of a whole raw database into a Model, polygons in parallel.
#include <cstddef>
#include <functional>
#include <optional>
#include <span>

#include "format/btf_database.h"
#include "compress/channel_compressor.h"
#include "format/model_format.h"

namespace btfx::compress {

// Compression reads the raw database and writes the compressed model of format/.
using format::DatabaseInfo;
using format::DatabaseReader;
using format::Model;
using format::ModelChannel;
using format::PolygonTextures;
using format::presenceBits;

struct CompressOptions {
  ChannelOptions channel;
  bool best = false; // per-tensor choice of method (compressPolygonBest); channel.method is ignored
  size_t threads = 0; // 0 = all cores; results do not depend on it
  // Store RGB as lum/chroma (colour_space.h; 3-channel databases only): each channel under the same rule.
  ColourSpace colourSpace = ColourSpace::Rgb;
};

// The model channels of one polygon, channel by channel. A TPE channel that the term cap stops short
// of the rule switches to the method that meets it in the fewest bytes (ChannelOptions::switchAtTermCap).
// Throws Failure(Input) for non-finite samples.
std::vector<ModelChannel> compressPolygon(const PolygonTextures& p, const ChannelOptions& options,
                                          const std::string& where);

// Alpha at or above this is opaque: the 8-bit database's 255 (alpha is stored as u8).
constexpr float kOpaqueAlpha = 254.5f / 255.0f;

// The alpha samples a polygon's alpha channel compresses, texture-major: empty when the polygon has no
// alpha or is opaque in every present texture; missing textures' alpha is 0, as their colour samples.
std::vector<float> alphaSamples(const PolygonTextures& p);

// Paper 5.2: the polygon's alpha as one more channel, with the options' method (with `best`, the
// per-tensor choice), the per-texture RSS target read in 8-bit units (rssPerTexture / 255, as alpha is
// in [0, 1]). nullopt for an opaque polygon.
std::optional<ModelChannel> compressAlpha(const PolygonTextures& p, const ChannelOptions& options, bool best,
                                          const std::string& where);

// Beyond the paper: each channel tensor compressed by svd, tpe3 and tpe4, keeping whichever meets the rule in
// the fewest stored bytes, and for three channels the polygon as one colour-mode tensor (colour_mode.h)
// where that meets the rule in fewer bytes than the three; bytes as coded where options.entropyCoded. The
// model records the method per tensor.
std::vector<ModelChannel> compressPolygonBest(const PolygonTextures& p, const ChannelOptions& options,
                                              const std::string& where);

// Stored bytes of a channel tensor: factors, coefficients and scales, DC; `coded`: with the factor block
// zstd-coded as a coded model (Model::entropyCoded) stores it.
size_t storedBytes(const ModelChannel& channel, bool coded = false);

// ChannelOptions for a method with the paper's conventions (DC separation for TPE, none for SVD).
ChannelOptions paperChannelOptions(Method method);

// How long compression took: reported by the command, never stored in the model (whose bytes are the
// same for the same input and options, whatever the thread count or the machine).
struct CompressTimings {
  std::vector<double> polygonCpuSeconds; // per polygon, every channel and alpha, CPU time of its thread
  double wallSeconds = 0;
};

// Compresses every polygon of an open database into a model. `onPolygon` (may be empty) is called
// once per finished polygon, from any thread; `timings` (may be null) receives the times.
Model compressDatabase(DatabaseReader& db, const CompressOptions& options,
                       const std::function<void()>& onPolygon = {}, CompressTimings* timings = nullptr);
// The same for the listed polygons of the database (each below its polygon count): a model of just
// those, in the order given, whose mesh keeps every vertex and the listed triangles. Their channels
// are what compressDatabase gives them (a polygon's compression depends only on its own textures), so
// a cluster run (cluster/) merges ranks' shares into the same bytes as one process.
Model compressPolygons(DatabaseReader& db, const CompressOptions& options, std::span<const size_t> polygons,
                       const std::function<void()>& onPolygon = {}, CompressTimings* timings = nullptr);

// The samples a channel decodes to, texture-major (for checks and tools).
std::vector<double> decodeModelChannel(const Grid& grid, const ModelChannel& channel);
// A polygon's colour channels decoded and, for a lum/chroma model, turned back to RGB:
// [channel][texture * texels + texel].
std::vector<std::vector<double>> decodeModelColour(const Model& model, size_t polygon);

} // namespace btfx::compress
