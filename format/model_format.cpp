#include "format/model_format.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>

#include <zstd.h>

#include "base/atomic_file.h"
#include "format/byte_io.h"
#include "format/crc32.h"
#include "format/texel_lattice.h"
#include "format/btf_database.h"

namespace btfx::format {
namespace {

constexpr char kMagic[8] = {'B', 'T', 'F', 'X', 'M', 'D', 'L', '\0'};
constexpr size_t kHeaderBytes = 128;
constexpr size_t kEntryBytes = 64;
constexpr size_t kAlign = 16;
constexpr uint32_t kEntryHasDc = 1;
constexpr uint32_t kEntryOpaque = 2; // alpha entries only: the polygon has no alpha (no terms, no arrays)
constexpr uint32_t kEntryFactoredDc = 4; // with kEntryHasDc: the DC block holds factors (version 4)
// Bits 3-4: the depth of the factor codes (version 4): 0 = 16 bits, 1 = 12, 2 = 10, 3 = 8.
constexpr uint32_t kEntryDepthShift = 3, kEntryDepthMask = 3u << kEntryDepthShift;
constexpr uint32_t kDepthBits[4] = {16, 12, 10, 8};
// Bit 5: the factor block is zstd-coded (version 4): u32 coded size n, then one zstd frame of n bytes whose
// content is the block as it would be stored uncoded.
constexpr uint32_t kEntryCoded = 1u << 5;
constexpr int kZstdLevel = 9; // level 19 saves 1.1% more and is 9x slower (the zstd CLI on a 3 MB compact model)
uint32_t depthCode(uint32_t bits) { return bits == 12 ? 1 : bits == 10 ? 2 : bits == 8 ? 3 : 0; }
constexpr uint32_t kFlagAlpha = 1;   // header: one alpha entry per polygon follows the colour entries
constexpr uint32_t kFlagLumChroma = 2; // header: the three colour channels are lum/chroma (colour_space.h)

uint64_t alignUp(uint64_t v, uint64_t a) { return (v + a - 1) / a * a; }

// Copies a vector's bytes to dst and returns the end; an empty vector (whose data() may be null) copies nothing.
template <typename T>
std::byte* copyOut(std::byte* dst, const std::vector<T>& v) {
  if (!v.empty()) std::memcpy(dst, v.data(), v.size() * sizeof(T));
  return dst + v.size() * sizeof(T);
}

// Places a block of `size` bytes at or after `offset`, aligned, not straddling a storage window.
uint64_t placeBlock(uint64_t offset, uint64_t size) {
  offset = alignUp(offset, kAlign);
  if (size <= kStorageWindow && offset / kStorageWindow != (offset + size - 1) / kStorageWindow)
    offset = alignUp(offset, kStorageWindow);
  return offset;
}

struct Layout {
  uint64_t factors = 0, scales = 0, dc = 0;
  std::vector<std::byte> coded; // the zstd-coded factor block (u32 size, frame) when the model is coded
};

uint64_t factorBytes(const std::vector<size_t>& dims, uint64_t terms, uint32_t bits = 16) {
  uint64_t n = 0;
  for (size_t d : dims) n += d;
  return (n * terms * bits + 7) / 8;
}

// Codes of fewer than 16 bits, packed: each in-memory q = c 2^(16-b) stored as c, b-bit two's complement,
// least significant bit first, one stream over the modes in order.
class BitWriter {
public:
  BitWriter(std::byte* out, uint32_t bits) : out_(out), bits_(bits) {}
  void put(int16_t q) {
    const uint32_t c = uint32_t(int32_t(q) >> (16 - bits_)) & ((1u << bits_) - 1);
    acc_ |= uint64_t(c) << used_;
    used_ += bits_;
    while (used_ >= 8) *out_++ = std::byte(acc_ & 0xFF), acc_ >>= 8, used_ -= 8;
  }
  void flush() {
    if (used_ > 0) *out_++ = std::byte(acc_ & 0xFF), acc_ = 0, used_ = 0;
  }

private:
  std::byte* out_;
  uint32_t bits_;
  uint64_t acc_ = 0;
  uint32_t used_ = 0;
};

class BitReader {
public:
  BitReader(std::span<const std::byte> in, uint32_t bits) : in_(in), bits_(bits) {}
  int16_t get() {
    while (used_ < bits_) acc_ |= uint64_t(std::to_integer<uint8_t>(in_[at_++])) << used_, used_ += 8;
    const uint32_t c = uint32_t(acc_ & ((1u << bits_) - 1));
    acc_ >>= bits_;
    used_ -= bits_;
    const int32_t v = int32_t(c << (32 - bits_)) >> (32 - bits_); // sign-extended
    return int16_t(v * (1 << (16 - bits_)));
  }

private:
  std::span<const std::byte> in_;
  uint32_t bits_;
  size_t at_ = 0;
  uint64_t acc_ = 0;
  uint32_t used_ = 0;
};
uint64_t scaleBytes(const std::vector<size_t>& dims, uint64_t terms) { return (dims.size() + 1) * terms * 4; }

// A factored DC's block: int16 x^0 [K][V], int16 x^1 [K][L], zeros to a 4-byte boundary, then f32 alpha[K],
// scale0[K], scale1[K].
uint64_t factoredDcVectorBytes(const Grid& g, uint64_t terms) { return (2 * terms * (g.views() + g.lights()) + 3) / 4 * 4; }
uint64_t factoredDcBytes(const Grid& g, uint64_t terms) { return factoredDcVectorBytes(g, terms) + 12 * terms; }

void writeDc(std::byte* at, const QuantizedDc& dc, const Grid& g) {
  if (!dc.factored()) {
    copyOut(at, dc.q);
    return;
  }
  std::byte* s = at + factoredDcVectorBytes(g, dc.factors.terms());
  copyOut(copyOut(at, dc.factors.q[0]), dc.factors.q[1]);
  copyOut(copyOut(copyOut(s, dc.factors.alpha), dc.factors.scales[0]), dc.factors.scales[1]);
}

// Tucker arrays: factors U0, U1, U2 then the core (int16); scales start with u32 ranks r0, r1, r2, 0.
constexpr uint64_t kTuckerRankBytes = 16;
uint64_t tuckerFactorBytes(const std::vector<size_t>& dims, const uint64_t r[3]) {
  return 2 * (dims[0] * r[0] + dims[1] * r[1] + dims[2] * r[2] + r[0] * r[1] * r[2]);
}
uint64_t tuckerScaleBytes(const uint64_t r[3]) { return kTuckerRankBytes + 4 * (2 * r[0] + r[1] + r[2]); }

// The factor block of an entry as stored uncoded, written at f (entryFactorBytes of them).
void writeFactors(std::byte* f, const ModelChannel& t) {
  if (t.method == Method::Tucker) {
    for (const std::vector<int16_t>& q : t.tucker.q) f = copyOut(f, q);
    copyOut(f, t.tucker.core);
  } else if (t.terms.bits == 16) {
    for (const std::vector<int16_t>& q : t.terms.q) f = copyOut(f, q);
  } else {
    BitWriter packed(f, t.terms.bits);
    for (const std::vector<int16_t>& q : t.terms.q)
      for (int16_t v : q) packed.put(v);
    packed.flush();
  }
}

uint64_t entryFactorBytes(const ModelChannel& t, const std::vector<size_t>& dims) {
  if (t.method != Method::Tucker) return factorBytes(dims, t.terms.terms(), t.terms.bits);
  const uint64_t r[3] = {t.tucker.ranks[0], t.tucker.ranks[1], t.tucker.ranks[2]};
  return tuckerFactorBytes(dims, r);
}
uint64_t entryScaleBytes(const ModelChannel& t, const std::vector<size_t>& dims) {
  if (t.method != Method::Tucker) return scaleBytes(dims, t.terms.terms());
  const uint64_t r[3] = {t.tucker.ranks[0], t.tucker.ranks[1], t.tucker.ranks[2]};
  return tuckerScaleBytes(r);
}
uint32_t entryTerms(const ModelChannel& t) {
  return uint32_t(t.method == Method::Tucker ? t.tucker.ranks[0] : t.terms.terms());
}

// A zstd context as coded models use it: level kZstdLevel, each frame with its content size and checksum (a
// block that decodes is the block written).
using ZstdContext = std::unique_ptr<ZSTD_CCtx, size_t (*)(ZSTD_CCtx*)>;
ZstdContext zstdContext() {
  ZstdContext c(ZSTD_createCCtx(), ZSTD_freeCCtx);
  ZSTD_CCtx_setParameter(c.get(), ZSTD_c_compressionLevel, kZstdLevel);
  ZSTD_CCtx_setParameter(c.get(), ZSTD_c_checksumFlag, 1);
  return c;
}

// An entry's factor block (`bytes` of it uncoded) as a coded model stores it: u32 size n, then n bytes of one frame.
std::vector<std::byte> codedFactors(ZSTD_CCtx* cctx, const ModelChannel& t, uint64_t bytes) {
  std::vector<std::byte> raw(bytes);
  writeFactors(raw.data(), t);
  std::vector<std::byte> coded(4 + ZSTD_compressBound(raw.size()));
  const size_t n = ZSTD_compress2(cctx, coded.data() + 4, coded.size() - 4, raw.data(), raw.size());
  if (ZSTD_isError(n)) throw Failure(runtimeError(std::string("zstd: ") + ZSTD_getErrorName(n)));
  const uint32_t size = uint32_t(n);
  std::memcpy(coded.data(), &size, 4);
  coded.resize(4 + n);
  return coded;
}

// Whether a Tucker channel's arrays agree with its ranks and the grid's packed dims.
bool tuckerConsistent(const QuantizedTucker& t, const std::vector<size_t>& dims) {
  if (t.dims != dims || t.ranks.size() != 3 || t.q.size() != 3 || t.scales.size() != 3) return false;
  for (size_t m = 0; m < 3; ++m)
    if (t.ranks[m] > dims[m] || t.q[m].size() != t.ranks[m] * dims[m] || t.scales[m].size() != t.ranks[m]) return false;
  return t.core.size() == t.coreSize() && t.coreScales.size() == t.ranks[0] && t.ranks[0] <= kMaxModelTerms;
}

Error bad(const std::string& file, const std::string& field, const std::string& message) {
  return inputError(file, field, message);
}

struct Problem {
  std::string field, message; // empty message: none
};

// What is wrong with the model's colour-mode polygons (colour_terms.h): all three colour entries of such a
// polygon are colour-mode, channel 0's holds the terms, the others none; alpha is never colour-mode.
Problem colourModeProblem(const Model& m) {
  const auto tensor = [](size_t i) { return "tensor " + std::to_string(i); };
  for (size_t p = 0; p < m.polygonCount(); ++p) {
    size_t colour = 0;
    for (size_t c = 0; c < m.channels; ++c) colour += m.tensors[p * m.channels + c].method == Method::Colour;
    if (colour == 0) continue;
    if (m.channels != kColourModeChannels || colour != m.channels)
      return {tensor(p * m.channels), "a colour-mode polygon needs all of its " + std::to_string(kColourModeChannels) +
                                          " colour entries colour-mode (" + std::to_string(colour) + " of " +
                                          std::to_string(m.channels) + " are)"};
    for (size_t c = 1; c < m.channels; ++c)
      if (m.tensors[p * m.channels + c].terms.terms() != 0)
        return {tensor(p * m.channels + c), "a colour-mode polygon's terms are all in its channel 0 entry"};
  }
  for (size_t p = 0; p < m.alpha.size(); ++p)
    if (m.alpha[p] && m.alpha[p]->method == Method::Colour) return {"alpha entry " + std::to_string(p), "alpha cannot be colour-mode"};
  return {};
}

} // namespace

std::vector<uint32_t> presenceBits(std::span<const uint8_t> present) {
  std::vector<uint32_t> words((present.size() + 31) / 32, 0);
  for (size_t t = 0; t < present.size(); ++t)
    if (present[t]) words[t / 32] |= 1u << (t % 32);
  return words;
}

size_t factorBlockBytes(const ModelChannel& t, bool coded) {
  const std::vector<size_t>& dims = t.method == Method::Tucker ? t.tucker.dims : t.terms.dims;
  const uint64_t bytes = entryFactorBytes(t, dims);
  if (!coded || bytes == 0) return bytes;
  const ZstdContext cctx = zstdContext();
  return codedFactors(cctx.get(), t, bytes).size();
}

std::vector<std::byte> encodeModel(const Model& model) {
  const Grid& g = model.grid;
  if (!meshProblem(model.mesh).empty()) throw Failure(inputError({}, "mesh", meshProblem(model.mesh)));
  if (model.tensors.size() != model.polygonCount() * model.channels)
    throw Failure(inputError({}, "tensors", "count does not match polygons x channels"));
  if (!model.alpha.empty() && model.alpha.size() != model.polygonCount())
    throw Failure(inputError({}, "alpha", "count does not match polygons"));
  if (model.colourSpace == ColourSpace::LumChroma && model.channels != 3)
    throw Failure(inputError({}, "colour space", "lum/chroma needs 3 colour channels"));
  const uint64_t words = model.presenceWords();
  if (!model.presence.empty() && model.presence.size() != model.polygonCount() * words)
    throw Failure(inputError({}, "presence", "size does not match polygons x presence words"));
  if (!elevationStartValid(model.viewElevationStartDeg) || !elevationStartValid(model.lightElevationStartDeg))
    throw Failure(inputError({}, "elevation start", "not in [-90, 90] degrees"));
  if (const Problem colour = colourModeProblem(model); !colour.message.empty())
    throw Failure(inputError({}, colour.field, colour.message));

  // Every entry of the table: colour tensors, then one alpha entry per polygon (null = opaque).
  std::vector<const ModelChannel*> entries;
  for (const ModelChannel& t : model.tensors) entries.push_back(&t);
  for (const auto& a : model.alpha) entries.push_back(a ? &*a : nullptr);

  const uint64_t meshBytes = model.mesh.positions.size() * 4 + model.mesh.indices.size() * 4;
  const uint64_t tableOffset = kHeaderBytes + meshBytes;
  const uint64_t payloadOffset = alignUp(tableOffset + entries.size() * kEntryBytes, kAlign);

  const uint64_t presenceBytes = model.polygonCount() * words * 4;
  const uint64_t presenceOffset = placeBlock(0, presenceBytes);
  std::vector<Layout> layouts(entries.size());
  uint64_t cursor = presenceOffset + presenceBytes;
  const ZstdContext cctx = model.entropyCoded ? zstdContext() : ZstdContext(nullptr, ZSTD_freeCCtx); // one for every entry
  for (size_t i = 0; i < entries.size(); ++i) {
    if (!entries[i]) continue;
    const ModelChannel& t = *entries[i];
    const std::vector<size_t> dims = packedDims(t.method, g);
    if (t.method == Method::Tucker ? !tuckerConsistent(t.tucker, dims)
                                   : t.terms.dims != dims || t.terms.terms() > kMaxModelTerms || !validCodeBits(t.terms.bits))
      throw Failure(inputError({}, "tensor " + std::to_string(i), "terms do not match the grid"));
    uint64_t stored = entryFactorBytes(t, dims);
    if (model.entropyCoded && stored > 0) {
      layouts[i].coded = codedFactors(cctx.get(), t, stored);
      stored = layouts[i].coded.size();
    }
    layouts[i].factors = placeBlock(cursor, stored);
    cursor = layouts[i].factors + stored;
    layouts[i].scales = placeBlock(cursor, entryScaleBytes(t, dims));
    cursor = layouts[i].scales + entryScaleBytes(t, dims);
    if (t.dc.factored()) {
      const QuantizedExpansion& f = t.dc.factors;
      if (f.dims != std::vector<size_t>{g.views(), g.lights()} || f.terms() > std::min(g.views(), g.lights()))
        throw Failure(inputError({}, "tensor " + std::to_string(i), "DC factors do not match the grid"));
      layouts[i].dc = placeBlock(cursor, factoredDcBytes(g, f.terms()));
      cursor = layouts[i].dc + factoredDcBytes(g, f.terms());
    } else {
      layouts[i].dc = placeBlock(cursor, g.textures() * 2);
      cursor = layouts[i].dc + (t.dc.q.empty() ? 0 : g.textures() * 2);
    }
  }
  const uint64_t payloadBytes = alignUp(cursor, kAlign);

  ByteWriter w;
  w.putArray(std::span<const char>(kMagic, 8));
  w.put(kModelVersion);
  w.put(uint32_t((model.alpha.empty() ? 0 : kFlagAlpha) | (model.colourSpace == ColourSpace::LumChroma ? kFlagLumChroma : 0)));
  w.put(uint32_t(model.polygonCount()));
  w.put(uint32_t(model.mesh.vertexCount()));
  w.put(model.channels);
  for (size_t n : {g.texels, g.viewTheta, g.viewPhi, g.lightTheta, g.lightPhi}) w.put(uint32_t(n));
  for (float s : model.stepDegrees) w.put(s);
  w.put(payloadOffset);
  w.put(payloadBytes);
  w.put(model.viewElevationStartDeg);
  w.put(model.lightElevationStartDeg);
  w.put(presenceOffset);
  w.put(uint32_t(words));
  w.padTo(kHeaderBytes);
  w.putArray(std::span<const float>(model.mesh.positions));
  w.putArray(std::span<const uint32_t>(model.mesh.indices));
  for (size_t i = 0; i < entries.size(); ++i) {
    if (!entries[i]) { // an opaque polygon's alpha entry: no arrays
      w.put(uint32_t(Method::Svd));
      w.put(uint32_t(0));
      w.put(kEntryOpaque);
      for (int k = 0; k < 13; ++k) w.put(uint32_t(0));
      continue;
    }
    const ModelChannel& t = *entries[i];
    w.put(uint32_t(t.method));
    w.put(entryTerms(t));
    const uint32_t depth = t.method == Method::Tucker ? 0 : depthCode(t.terms.bits) << kEntryDepthShift;
    const uint32_t coded = layouts[i].coded.empty() ? 0 : kEntryCoded;
    w.put(uint32_t(t.dc.q.empty() ? 0 : kEntryHasDc | (t.dc.factored() ? kEntryFactoredDc : 0)) | depth | coded);
    w.put(t.powerIterations);
    w.put(layouts[i].factors);
    w.put(layouts[i].scales);
    w.put(layouts[i].dc);
    w.put(t.dc.factored() ? 0.0f : t.dc.scale); // a factored DC's scale follows from its factors
    w.put(uint32_t(t.dc.factors.terms())); // DC terms (version 2 stored compression seconds here)
    w.put(t.residualSquared);
    w.put(t.targetSquared);
  }
  w.padTo(kAlign);
  std::vector<std::byte>& bytes = w.bytes();
  bytes.resize(payloadOffset + payloadBytes + 4, std::byte{0});
  std::byte* presence = bytes.data() + payloadOffset + presenceOffset;
  if (model.presence.empty()) { // every texture present: all T bits set, none beyond
    std::vector<uint32_t> all = presenceBits(std::vector<uint8_t>(g.textures(), 1));
    for (size_t p = 0; p < model.polygonCount(); ++p) std::memcpy(presence + p * words * 4, all.data(), words * 4);
  } else {
    for (size_t p = 0; p < model.polygonCount(); ++p)
      if (const uint32_t last = model.presence[(p + 1) * words - 1]; g.textures() % 32 && last >> (g.textures() % 32))
        throw Failure(inputError({}, "presence", "bits set beyond the last texture"));
    std::memcpy(presence, model.presence.data(), presenceBytes);
  }
  for (size_t i = 0; i < entries.size(); ++i) {
    if (!entries[i]) continue;
    const ModelChannel& t = *entries[i];
    std::byte* f = bytes.data() + payloadOffset + layouts[i].factors;
    if (layouts[i].coded.empty()) writeFactors(f, t);
    else copyOut(f, layouts[i].coded);
    if (t.method == Method::Tucker) {
      const QuantizedTucker& k = t.tucker;
      std::byte* s = bytes.data() + payloadOffset + layouts[i].scales;
      const uint32_t ranks[4] = {uint32_t(k.ranks[0]), uint32_t(k.ranks[1]), uint32_t(k.ranks[2]), 0};
      std::memcpy(s, ranks, kTuckerRankBytes);
      s += kTuckerRankBytes;
      for (const std::vector<float>& sc : k.scales) s = copyOut(s, sc);
      copyOut(s, k.coreScales);
      writeDc(bytes.data() + payloadOffset + layouts[i].dc, t.dc, g);
      continue;
    }
    std::byte* s = copyOut(bytes.data() + payloadOffset + layouts[i].scales, t.terms.alpha);
    for (const std::vector<float>& sc : t.terms.scales) s = copyOut(s, sc);
    writeDc(bytes.data() + payloadOffset + layouts[i].dc, t.dc, g);
  }
  const uint32_t crc = crc32(std::span<const std::byte>(bytes).first(bytes.size() - 4));
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
  return std::move(bytes);
}

void writeModel(const std::filesystem::path& path, const Model& model) {
  writeFileAtomic(path, encodeModel(model));
}

Result<Model> decodeModel(std::span<const std::byte> bytes, const std::string& file) {
  if (bytes.size() < kHeaderBytes + 4) return bad(file, "header", "truncated: too short for a model");
  if (std::memcmp(bytes.data(), kMagic, 8) != 0) return bad(file, "magic", "not a btfx compressed model");
  ByteReader r(bytes);
  r.skip(8);
  uint32_t version = 0, flags = 0, polygons = 0, vertices = 0, channels = 0, dims[5] = {}, words = 0;
  r.get(version);
  if (version < kOldestModelVersion || version > kModelVersion)
    return bad(file, "version",
               "version " + std::to_string(version) + " (this btfx reads " + std::to_string(kOldestModelVersion) +
                   " to " + std::to_string(kModelVersion) + "; re-run `btfx compress`)");
  r.get(flags);
  r.get(polygons);
  r.get(vertices);
  r.get(channels);
  for (uint32_t& d : dims) r.get(d);
  Model model;
  for (float& s : model.stepDegrees) r.get(s);
  uint64_t payloadOffset = 0, payloadBytes = 0, presenceOffset = 0;
  r.get(payloadOffset);
  r.get(payloadBytes);
  r.get(model.viewElevationStartDeg);
  r.get(model.lightElevationStartDeg);
  r.get(presenceOffset);
  r.get(words);
  if (flags & ~(kFlagAlpha | kFlagLumChroma)) return bad(file, "flags", "unknown flags set");
  if (polygons == 0 || polygons > kMaxPolygons) return bad(file, "polygon count", "out of range");
  if (vertices > kMaxVertices) return bad(file, "vertex count", "out of range");
  if (channels == 0 || channels > kMaxChannels) return bad(file, "channels", "out of range");
  if (dims[0] == 0 || dims[0] > kMaxTexels) return bad(file, "texel count", "out of range");
  if (triangleSide(dims[0]) == 0)
    return bad(file, "texel count", std::to_string(dims[0]) + " is not a triangle number n(n+1)/2 (the texel lattice)");
  for (size_t b = 100; b < kHeaderBytes; ++b)
    if (bytes[b] != std::byte{0}) return bad(file, "header", "reserved byte " + std::to_string(b) + " is not zero");
  for (int k = 1; k < 5; ++k)
    if (dims[k] == 0 || dims[k] > kMaxAngleSteps) return bad(file, "angle steps", "out of range");
  model.grid = {dims[0], dims[1], dims[2], dims[3], dims[4]};
  if (model.grid.textures() > kMaxTextures) return bad(file, "textures", "too many per polygon");
  model.channels = channels;
  if ((flags & kFlagLumChroma) && channels != 3) return bad(file, "flags", "lum/chroma colour needs 3 channels");
  model.colourSpace = (flags & kFlagLumChroma) ? ColourSpace::LumChroma : ColourSpace::Rgb;
  if (const std::string problem = samplingProblem(model.grid, model.stepDegrees); !problem.empty())
    return bad(file, "sampling interval", problem);
  if (!elevationStartValid(model.viewElevationStartDeg))
    return bad(file, "view elevation start", "not in [-90, 90] degrees");
  if (!elevationStartValid(model.lightElevationStartDeg))
    return bad(file, "light elevation start", "not in [-90, 90] degrees");
  if (words != model.presenceWords()) return bad(file, "presence words", "do not match the texture count");
  // Section sizes, all bounded above, so none of these sums overflows.
  const uint64_t meshBytes = uint64_t(vertices) * 12 + uint64_t(polygons) * 12;
  const uint64_t tensors = uint64_t(polygons) * channels;
  const uint64_t entries = tensors + ((flags & kFlagAlpha) ? polygons : 0);
  const uint64_t tableEnd = kHeaderBytes + meshBytes + entries * kEntryBytes;
  if (tableEnd > bytes.size()) return bad(file, "table", "truncated");
  if (payloadOffset != alignUp(tableEnd, kAlign) || payloadBytes > bytes.size() ||
      payloadOffset > bytes.size() - payloadBytes || payloadOffset + payloadBytes + 4 != bytes.size())
    return bad(file, "payload", "size does not match the file (truncated or trailing bytes)");
  uint32_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 4, 4);
  if (crc32(bytes.first(bytes.size() - 4)) != stored) return bad(file, "checksum", "mismatch (corrupt file)");

  r.seek(kHeaderBytes);
  r.getArray(model.mesh.positions, size_t(vertices) * 3);
  r.getArray(model.mesh.indices, size_t(polygons) * 3);
  if (const std::string problem = meshProblem(model.mesh); !problem.empty()) return bad(file, "mesh", problem);
  const std::span<const std::byte> payload = bytes.subspan(payloadOffset, payloadBytes);
  auto fits = [&](uint64_t off, uint64_t size) { return off <= payload.size() && size <= payload.size() - off; };
  std::unique_ptr<ZSTD_DCtx, size_t (*)(ZSTD_DCtx*)> dctx(nullptr, ZSTD_freeDCtx);

  const uint64_t presenceBytes = uint64_t(polygons) * words * 4;
  if (presenceOffset % 4 || !fits(presenceOffset, presenceBytes)) return bad(file, "presence", "array outside the payload");
  ByteReader pr(payload.subspan(presenceOffset, presenceBytes));
  pr.getArray(model.presence, size_t(polygons) * words);
  if (const size_t tail = model.grid.textures() % 32; tail)
    for (uint64_t p = 0; p < polygons; ++p)
      if (model.presence[(p + 1) * words - 1] >> tail)
        return bad(file, "presence", "bits set beyond the last texture (polygon " + std::to_string(p) + ")");

  // Every array of the payload, to check that none overlaps another.
  struct Span {
    uint64_t offset, size, entry;
  };
  constexpr uint64_t kPresenceEntry = ~uint64_t(0);
  std::vector<Span> arrays;
  arrays.reserve(size_t(entries) * 3 + 1);
  if (presenceBytes) arrays.push_back({presenceOffset, presenceBytes, kPresenceEntry});
  model.tensors.resize(tensors);
  if (flags & kFlagAlpha) model.alpha.resize(polygons);
  for (uint64_t i = 0; i < entries; ++i) {
    const bool isAlpha = i >= tensors;
    const std::string field = isAlpha ? "alpha entry " + std::to_string(i - tensors) : "tensor " + std::to_string(i);
    uint32_t method = 0, terms = 0, entryFlags = 0, iterations = 0;
    uint64_t factors = 0, scales = 0, dc = 0;
    ModelChannel t;
    r.get(method);
    r.get(terms);
    r.get(entryFlags);
    r.get(iterations);
    r.get(factors);
    r.get(scales);
    r.get(dc);
    r.get(t.dc.scale);
    uint32_t reserved = 0; // version 4: DC terms; 3: zero; 2: compression seconds, which a reader ignores
    r.get(reserved);
    const uint32_t dcTerms = version >= 4 && (entryFlags & kEntryFactoredDc) ? reserved : 0;
    if (version >= 3 && reserved != dcTerms) return bad(file, field, "reserved word is not zero");
    r.get(t.residualSquared);
    r.get(t.targetSquared);
    if (isAlpha && entryFlags == kEntryOpaque) {
      if (terms != 0) return bad(file, field, "an opaque polygon's entry has terms");
      continue; // alpha[p] stays nullopt
    }
    if (method > uint32_t(kLastMethod)) return bad(file, field, "unknown method " + std::to_string(method));
    if (terms > kMaxModelTerms) return bad(file, field, "term count out of range");
    const uint32_t knownFlags = kEntryHasDc | (version >= 4 ? kEntryFactoredDc | kEntryDepthMask | kEntryCoded : 0);
    if (entryFlags & ~knownFlags) return bad(file, field, "unknown flags");
    const bool factoredDc = entryFlags & kEntryFactoredDc;
    if (factoredDc && (!(entryFlags & kEntryHasDc) || dcTerms == 0 || dcTerms > std::min(model.grid.views(), model.grid.lights())))
      return bad(file, field, "factored DC terms out of range");
    if (factoredDc && t.dc.scale != 0.0f) return bad(file, field, "a factored DC's scale is not zero");
    t.method = Method(method);
    t.powerIterations = iterations;
    const std::vector<size_t> mdims = packedDims(t.method, model.grid);
    const uint32_t bits = kDepthBits[(entryFlags & kEntryDepthMask) >> kEntryDepthShift];
    if (bits != 16 && t.method == Method::Tucker) return bad(file, field, "a tucker entry's factors are 16-bit");
    uint64_t fb = factorBytes(mdims, terms, bits), sb = scaleBytes(mdims, terms);
    const uint64_t db = factoredDc ? factoredDcBytes(model.grid, dcTerms) : model.grid.textures() * 2;
    uint64_t ranks[3] = {};
    if (t.method == Method::Tucker) {
      uint32_t rankHeader[4] = {};
      if (scales % 4 || !fits(scales, kTuckerRankBytes)) return bad(file, field, "array outside the payload");
      std::memcpy(rankHeader, payload.data() + scales, kTuckerRankBytes);
      for (size_t m = 0; m < 3; ++m) ranks[m] = rankHeader[m];
      const bool empty = ranks[0] == 0 && ranks[1] == 0 && ranks[2] == 0;
      if (ranks[0] != terms || rankHeader[3] != 0 || (!empty && (ranks[1] == 0 || ranks[2] == 0)) ||
          ranks[0] > mdims[0] || ranks[1] > mdims[1] || ranks[2] > mdims[2])
        return bad(file, field, "tucker ranks out of range");
      fb = tuckerFactorBytes(mdims, ranks);
      sb = tuckerScaleBytes(ranks);
    }
    // A coded factor block: u32 size n, then a zstd frame of n bytes that decodes to exactly fb bytes.
    std::vector<std::byte> decoded;
    uint64_t storedFactors = fb;
    if ((entryFlags & kEntryCoded) && fb > 0) {
      uint32_t n = 0;
      if (!fits(factors, 4)) return bad(file, field, "array outside the payload");
      std::memcpy(&n, payload.data() + factors, 4);
      storedFactors = 4 + uint64_t(n);
      if (!fits(factors, storedFactors)) return bad(file, field, "array outside the payload");
      decoded.resize(fb);
      if (!dctx) dctx.reset(ZSTD_createDCtx()); // one context for every coded entry of the file
      const size_t got = ZSTD_decompressDCtx(dctx.get(), decoded.data(), decoded.size(), payload.data() + factors + 4, n);
      if (ZSTD_isError(got) || got != fb) return bad(file, field, "coded factors do not decode to the entry's factor block");
    } else if (entryFlags & kEntryCoded) {
      return bad(file, field, "coded flag on an entry without factors");
    }
    if (entryFlags & kEntryCoded) model.entropyCoded = true;
    const std::span<const std::byte> factorBlock = decoded.empty() ? payload.subspan(factors, fb) : std::span<const std::byte>(decoded);
    if (!fits(factors, storedFactors) || factors % 2 || !fits(scales, sb) || scales % 4 ||
        ((entryFlags & kEntryHasDc) && (!fits(dc, db) || dc % 2)))
      return bad(file, field, "array outside the payload");
    for (const Span a : {Span{factors, storedFactors, i}, Span{scales, sb, i}, Span{dc, (entryFlags & kEntryHasDc) ? db : 0, i}}) {
      if (a.size == 0) continue;
      if (a.offset / kStorageWindow != (a.offset + a.size - 1) / kStorageWindow)
        return bad(file, field, "array straddles a 128 MiB storage window");
      arrays.push_back(a);
    }
    ByteReader f(factorBlock), s(payload.subspan(scales, sb));
    if (t.method == Method::Tucker) {
      QuantizedTucker& k = t.tucker;
      k.dims = mdims;
      k.ranks.assign(ranks, ranks + 3);
      k.q.resize(3);
      k.scales.resize(3);
      for (size_t m = 0; m < 3; ++m) f.getArray(k.q[m], size_t(ranks[m] * mdims[m]));
      f.getArray(k.core, size_t(ranks[0] * ranks[1] * ranks[2]));
      s.skip(kTuckerRankBytes);
      for (size_t m = 0; m < 3; ++m) s.getArray(k.scales[m], size_t(ranks[m]));
      s.getArray(k.coreScales, size_t(ranks[0]));
      for (const auto& sc : k.scales)
        for (float v : sc)
          if (!std::isfinite(v)) return bad(file, field, "scale not finite");
      for (float v : k.coreScales)
        if (!std::isfinite(v)) return bad(file, field, "core scale not finite");
      t.terms.dims = mdims;
      t.terms.q.resize(3);
      t.terms.scales.resize(3);
    } else {
    t.terms.dims = mdims;
    t.terms.bits = bits;
    t.terms.q.resize(mdims.size());
    t.terms.scales.resize(mdims.size());
    if (bits == 16) {
      for (size_t m = 0; m < mdims.size(); ++m) f.getArray(t.terms.q[m], size_t(terms) * mdims[m]);
    } else {
      BitReader packed(factorBlock, bits);
      for (size_t m = 0; m < mdims.size(); ++m) {
        t.terms.q[m].resize(size_t(terms) * mdims[m]);
        for (int16_t& v : t.terms.q[m]) v = packed.get();
      }
    }
    s.getArray(t.terms.alpha, terms);
    for (size_t m = 0; m < mdims.size(); ++m) s.getArray(t.terms.scales[m], terms);
    for (float v : t.terms.alpha)
      if (!std::isfinite(v)) return bad(file, field, "coefficient not finite");
    for (const auto& sc : t.terms.scales)
      for (float v : sc)
        if (!std::isfinite(v)) return bad(file, field, "scale not finite");
    }
    if (factoredDc) {
      QuantizedExpansion& dcf = t.dc.factors;
      dcf.dims = {model.grid.views(), model.grid.lights()};
      dcf.q.resize(2);
      dcf.scales.resize(2);
      ByteReader d(payload.subspan(dc, db));
      d.getArray(dcf.q[0], size_t(dcTerms) * dcf.dims[0]);
      d.getArray(dcf.q[1], size_t(dcTerms) * dcf.dims[1]);
      ByteReader ds(payload.subspan(dc + factoredDcVectorBytes(model.grid, dcTerms), 12 * uint64_t(dcTerms)));
      ds.getArray(dcf.alpha, dcTerms);
      for (std::vector<float>& sc : dcf.scales) ds.getArray(sc, dcTerms);
      for (float v : dcf.alpha)
        if (!std::isfinite(v)) return bad(file, field, "DC coefficient not finite");
      for (const auto& sc : dcf.scales)
        for (float v : sc)
          if (!std::isfinite(v)) return bad(file, field, "DC scale not finite");
      expandDc(t.dc);
      if (!std::isfinite(t.dc.scale)) return bad(file, field, "DC out of float range");
    } else if (entryFlags & kEntryHasDc) {
      ByteReader d(payload.subspan(dc, db));
      d.getArray(t.dc.q, model.grid.textures());
      if (!std::isfinite(t.dc.scale)) return bad(file, field, "DC scale not finite");
    }
    if (isAlpha) model.alpha[i - tensors] = std::move(t);
    else model.tensors[i] = std::move(t);
  }
  // No two arrays share a byte (a table edited by hand or by a fault could alias factors).
  std::sort(arrays.begin(), arrays.end(), [](const Span& a, const Span& b) { return a.offset < b.offset; });
  for (size_t k = 1; k < arrays.size(); ++k)
    if (arrays[k - 1].offset + arrays[k - 1].size > arrays[k].offset) {
      const uint64_t e = std::max(arrays[k - 1].entry, arrays[k].entry);
      return bad(file, e == kPresenceEntry ? "presence" : (e >= tensors ? "alpha entry " + std::to_string(e - tensors) : "tensor " + std::to_string(e)),
                 "its arrays overlap another array in the payload");
    }
  if (const Problem colour = colourModeProblem(model); !colour.message.empty()) return bad(file, colour.field, colour.message);
  return model;
}

Result<Model> readModel(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) return bad(file, {}, "cannot open");
  if (size > kMaxModelBytes) return bad(file, {}, "larger than any model btfx writes");
  std::ifstream in(path, std::ios::binary);
  std::vector<std::byte> bytes(size);
  if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size))) return bad(file, {}, "cannot read");
  return decodeModel(bytes, file);
}

} // namespace btfx::format
