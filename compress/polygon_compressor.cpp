#include "compress/polygon_compressor.h"
#include "compress/colour_mode.h"
#include "compress/colour_space.h"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <mutex>

#include "base/cpu_time.h"
#include "base/parallel.h"
#include "format/colour_terms.h"

namespace btfx::compress {

ChannelOptions paperChannelOptions(Method method) {
  ChannelOptions o;
  o.method = method;
  o.separateDc = method != Method::Svd;
  return o;
}

namespace {

ModelChannel compressOne(const Grid& grid, std::span<const float> values, const ChannelOptions& options,
                         const std::string& label, std::span<const uint8_t> present) {
  ChannelResult r = compressChannel(grid, values, options, label.c_str(), present);
  ModelChannel m;
  m.method = r.method;
  m.dc = std::move(r.dc);
  m.terms = std::move(r.terms);
  m.tucker = std::move(r.tucker);
  m.powerIterations = uint32_t(r.stats.powerIterations);
  m.nonConverged = uint32_t(r.stats.nonConverged);
  m.residualSquared = r.stats.residualSquared;
  m.targetSquared = r.stats.targetSquared;
  return m;
}

// Keeps whichever of the two meets the rule in fewer stored bytes; where neither does, whichever comes
// closer to it (the term cap stopped both: bytes are then the cap's, and the error is what differs).
void keepBetter(ModelChannel& best, ModelChannel&& got, bool coded) {
  const bool met = got.residualSquared <= got.targetSquared;
  const bool bestMet = best.residualSquared <= best.targetSquared;
  const bool better = met ? !bestMet || storedBytes(got, coded) < storedBytes(best, coded)
                          : !bestMet && got.residualSquared / got.targetSquared < best.residualSquared / best.targetSquared;
  if (better) best = std::move(got);
}

ChannelOptions withMethod(const ChannelOptions& options, Method m) {
  ChannelOptions o = options;
  o.method = m;
  o.separateDc = m != Method::Svd;
  return o;
}

constexpr Method kAllMethods[] = {Method::Svd, Method::Tpe3, Method::Tpe4};

bool meetsRule(const ModelChannel& c) { return c.residualSquared <= c.targetSquared; }

// compressOne, and where a TPE method stops at the term cap without meeting the rule (glossy data:
// sharp highlights are far from a few rank-1 terms), the other methods too, keeping whichever meets the
// rule in the fewest bytes. The SVD needs at most min(texels, textures) terms to meet any rule, so it
// always does where the cap allows that many.
ModelChannel compressMeetingRule(const Grid& grid, std::span<const float> values, const ChannelOptions& options,
                                 const std::string& label, std::span<const uint8_t> present) {
  ModelChannel chosen = compressOne(grid, values, options, label, present);
  if (meetsRule(chosen) || options.method == Method::Svd || options.method == Method::Tucker ||
      !options.switchAtTermCap)
    return chosen;
  for (Method m : kAllMethods)
    if (m != options.method)
      keepBetter(chosen, compressOne(grid, values, withMethod(options, m), label, present), options.entropyCoded);
  return chosen;
}

bool anyMissing(const PolygonTextures& p) { return std::find(p.present.begin(), p.present.end(), uint8_t(0)) != p.present.end(); }

// Whether colour as a mode applies: three channels, and missing textures treated as the paper treats them.
bool colourModeApplies(const PolygonTextures& p, const ChannelOptions& options) {
  return p.channels == format::kColourModeChannels && (options.missing == MissingMode::Dc || !anyMissing(p));
}

size_t polygonBytes(std::span<const ModelChannel> channels, bool coded) {
  size_t n = 0;
  for (const ModelChannel& c : channels) n += storedBytes(c, coded);
  return n;
}
bool allMeetRule(std::span<const ModelChannel> channels) {
  return std::all_of(channels.begin(), channels.end(), [](const ModelChannel& c) { return meetsRule(c); });
}

// The polygon's colour-mode entries, or per-channel tpe3 where colour as a mode does not apply (missing
// textures with MissingMode::Weighted) or where the term cap stops it short of the rule and tpe3 meets it.
std::vector<ModelChannel> compressColourMeetingRule(const PolygonTextures& p, const ChannelOptions& options,
                                                    const std::string& where) {
  if (!colourModeApplies(p, options)) return compressPolygon(p, withMethod(options, Method::Tpe3), where);
  std::vector<ModelChannel> colour = compressColourPolygon(p, options, where);
  if (meetsRule(colour[0]) || !options.switchAtTermCap) return colour;
  std::vector<ModelChannel> channels = compressPolygon(p, withMethod(options, Method::Tpe3), where);
  return allMeetRule(channels) ? channels : colour;
}

} // namespace

std::vector<ModelChannel> compressPolygon(const PolygonTextures& p, const ChannelOptions& options,
                                          const std::string& where) {
  if (options.method == Method::Colour) return compressColourMeetingRule(p, options, where);
  std::vector<ModelChannel> out;
  for (size_t c = 0; c < p.channels; ++c)
    out.push_back(compressMeetingRule(p.grid, p.channel(c), options, where + " channel " + std::to_string(c), p.present));
  return out;
}

std::vector<float> alphaSamples(const PolygonTextures& p) {
  if (p.alpha.empty()) return {};
  const size_t texels = p.grid.texels;
  bool translucent = false;
  for (size_t t = 0; t < p.grid.textures() && !translucent; ++t)
    if (p.present[t])
      for (size_t i = 0; i < texels && !translucent; ++i) translucent = p.alpha[t * texels + i] < kOpaqueAlpha;
  if (!translucent) return {};
  std::vector<float> a = p.alpha;
  for (size_t t = 0; t < p.grid.textures(); ++t)
    if (!p.present[t]) std::fill_n(a.begin() + std::ptrdiff_t(t * texels), texels, 0.0f); // as colour samples
  return a;
}

std::optional<ModelChannel> compressAlpha(const PolygonTextures& p, const ChannelOptions& options, bool best,
                                          const std::string& where) {
  const std::vector<float> a = alphaSamples(p);
  if (a.empty()) return std::nullopt;
  ChannelOptions o = options;
  // Alpha is in [0, 1]: the per-texture RSS target is read in 8-bit units, as for u8 colour samples.
  if (o.rule.rssPerTexture) *o.rule.rssPerTexture /= 255.0;
  if (o.method == Method::Colour) o = withMethod(o, Method::Tpe3); // one channel: the colour mode's tpe3
  const std::string label = where + " alpha";
  if (!best) return compressMeetingRule(p.grid, a, o, label, p.present);
  ModelChannel chosen = compressOne(p.grid, a, withMethod(o, kAllMethods[0]), label, p.present);
  for (size_t k = 1; k < std::size(kAllMethods); ++k)
    keepBetter(chosen, compressOne(p.grid, a, withMethod(o, kAllMethods[k]), label, p.present), o.entropyCoded);
  return chosen;
}

size_t storedBytes(const ModelChannel& c, bool coded) {
  const size_t bytes = c.method == Method::Tucker ? tuckerBytes(c.tucker) + 16 + format::dcBytes(c.dc)
                                                  : format::expansionBytes(c.terms) + format::dcBytes(c.dc);
  return coded ? bytes - format::factorBlockBytes(c, false) + format::factorBlockBytes(c, true) : bytes;
}

std::vector<ModelChannel> compressPolygonBest(const PolygonTextures& p, const ChannelOptions& options,
                                              const std::string& where) {
  std::vector<ModelChannel> best = compressPolygon(p, withMethod(options, kAllMethods[0]), where);
  for (size_t k = 1; k < std::size(kAllMethods); ++k) {
    std::vector<ModelChannel> got = compressPolygon(p, withMethod(options, kAllMethods[k]), where);
    for (size_t c = 0; c < got.size(); ++c) keepBetter(best[c], std::move(got[c]), options.entropyCoded);
  }
  if (!colourModeApplies(p, options)) return best;
  std::vector<ModelChannel> colour = compressColourPolygon(p, withMethod(options, Method::Colour), where);
  if (meetsRule(colour[0]) && (!allMeetRule(best) || polygonBytes(colour, options.entropyCoded) < polygonBytes(best, options.entropyCoded))) return colour;
  return best;
}

Model compressDatabase(DatabaseReader& db, const CompressOptions& options, const std::function<void()>& onPolygon,
                       CompressTimings* timings) {
  std::vector<size_t> all(db.info().polygonCount());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  return compressPolygons(db, options, all, onPolygon, timings);
}

Model compressPolygons(DatabaseReader& db, const CompressOptions& options, std::span<const size_t> polygons,
                       const std::function<void()>& onPolygon, CompressTimings* timings) {
  const auto wallStart = std::chrono::steady_clock::now();
  const DatabaseInfo& info = db.info();
  Model model;
  model.grid = info.grid;
  model.channels = info.channels;
  const auto needThreeChannels = [&](bool needed, const char* what) {
    if (needed && info.channels != 3)
      throw Failure(inputError(db.path().string(), "channels", std::string(what) + " needs 3 colour channels, the database has " +
                                                      std::to_string(info.channels)));
  };
  needThreeChannels(options.colourSpace == ColourSpace::LumChroma, "lum/chroma colour");
  needThreeChannels(!options.best && options.channel.method == Method::Colour, "colour as a mode");
  model.colourSpace = options.colourSpace;
  std::copy(std::begin(info.stepDegrees), std::end(info.stepDegrees), model.stepDegrees);
  model.viewElevationStartDeg = info.viewElevationStartDeg;
  model.lightElevationStartDeg = info.lightElevationStartDeg;
  model.mesh.positions = info.mesh.positions;
  model.mesh.indices.reserve(polygons.size() * 3);
  for (size_t i : polygons) {
    if (i >= info.polygonCount()) throw Failure(runtimeError("compressPolygons: polygon " + std::to_string(i) + " beyond the database"));
    model.mesh.indices.insert(model.mesh.indices.end(), info.mesh.indices.begin() + std::ptrdiff_t(3 * i),
                              info.mesh.indices.begin() + std::ptrdiff_t(3 * i + 3));
  }
  model.tensors.resize(polygons.size() * info.channels);
  const size_t words = model.presenceWords();
  model.presence.resize(polygons.size() * words);
  if (info.hasAlpha) model.alpha.resize(polygons.size());
  std::mutex readMutex; // one file stream; reading is a small share of the work
  std::vector<double> cpuSeconds(polygons.size());
  parallelFor(polygons.size(), options.threads, [&](size_t i) {
    const double cpuStart = threadCpuSeconds();
    PolygonTextures p = [&] {
      std::lock_guard lock(readMutex);
      return db.read(polygons[i]).take();
    }();
    const std::string where = "polygon " + std::to_string(polygons[i]);
    if (model.colourSpace == ColourSpace::LumChroma) rgbToLumChroma(p.values, p.grid.textures() * p.grid.texels);
    std::vector<ModelChannel> channels =
        options.best ? compressPolygonBest(p, options.channel, where) : compressPolygon(p, options.channel, where);
    for (size_t c = 0; c < channels.size(); ++c) model.tensors[i * info.channels + c] = std::move(channels[c]);
    const std::vector<uint32_t> bits = presenceBits(p.present);
    std::copy(bits.begin(), bits.end(), model.presence.begin() + std::ptrdiff_t(i * words));
    if (info.hasAlpha) model.alpha[i] = compressAlpha(p, options.channel, options.best, where);
    cpuSeconds[i] = threadCpuSeconds() - cpuStart;
    if (onPolygon) onPolygon();
  });
  if (timings) {
    timings->polygonCpuSeconds = std::move(cpuSeconds);
    timings->wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  }
  return model;
}

std::vector<std::vector<double>> decodeModelColour(const Model& model, size_t polygon) {
  std::vector<std::vector<double>> out;
  if (format::colourMode(model, polygon))
    out = decodeColourPolygon(model.grid, std::span(model.tensors).subspan(polygon * model.channels, model.channels));
  else
    for (size_t c = 0; c < model.channels; ++c)
      out.push_back(decodeModelChannel(model.grid, model.tensors[polygon * model.channels + c]));
  if (model.colourSpace == ColourSpace::LumChroma) {
    const size_t n = model.grid.textures() * model.grid.texels;
    std::vector<double> all(3 * n);
    for (size_t c = 0; c < 3; ++c) std::copy(out[c].begin(), out[c].end(), all.begin() + std::ptrdiff_t(c * n));
    lumChromaToRgb(all, n);
    for (size_t c = 0; c < 3; ++c) out[c].assign(all.begin() + std::ptrdiff_t(c * n), all.begin() + std::ptrdiff_t((c + 1) * n));
  }
  return out;
}

std::vector<double> decodeModelChannel(const Grid& grid, const ModelChannel& channel) {
  if (channel.method == Method::Colour)
    throw Failure(runtimeError("decodeModelChannel: a colour-mode channel decodes with its polygon (decodeModelColour)"));
  ChannelResult r;
  r.method = channel.method;
  r.dims = packedDims(channel.method, grid);
  r.dc = channel.dc;
  r.terms = channel.terms;
  r.tucker = channel.tucker;
  return decodeChannel(grid, r);
}

} // namespace btfx::compress
