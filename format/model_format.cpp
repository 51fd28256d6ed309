#include "format/model_format.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>

#include <zstd.h>

#include "base/atomic_file.h"
#include "format/byte_io.h"
#include "format/model_file.h"
#include "format/model_layout.h"
#include "format/crc32.h"
#include "format/texel_lattice.h"
#include "format/btf_database.h"

namespace btfx::format {
using namespace layout;
namespace {

constexpr int kZstdLevel = 9; // level 19 saves 1.1% more and is 9x slower (the zstd CLI on a 3 MB compact model)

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


void writeDc(std::byte* at, const QuantizedDc& dc, const Grid& g) {
  if (!dc.factored()) {
    copyOut(at, dc.q);
    return;
  }
  std::byte* s = at + factoredDcVectorBytes(g, dc.factors.terms());
  copyOut(copyOut(at, dc.factors.q[0]), dc.factors.q[1]);
  copyOut(copyOut(copyOut(s, dc.factors.alpha), dc.factors.scales[0]), dc.factors.scales[1]);
}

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
// Entry i's method: a colour tensor, or (i >= tensors) a stored alpha entry.
Method entryMethod(const Model& m, size_t i) {
  return i < m.tensors.size() ? m.tensors[i].method : m.alpha[i - m.tensors.size()]->method;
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

std::vector<std::byte> encodeModel(const Model& model) { return encodeModel(model, model.entropyCoded); }

std::vector<std::byte> encodeModel(const Model& model, bool entropyCoded) {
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
  const Problem colour = colourModeProblem(
      model.polygonCount(), model.channels, model.hasAlpha(), [&](size_t i) { return entryMethod(model, i); },
      [&](size_t i) { return entryTerms(model.tensors.at(i)); }, [&](size_t p) { return bool(model.alpha[p]); });
  if (!colour.message.empty())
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
  const uint64_t checksumBytes = model.polygonCount() * 4; // one per polygon
  const uint64_t checksumOffset = placeBlock(presenceOffset + presenceBytes, checksumBytes);
  uint64_t cursor = checksumOffset + checksumBytes;
  const ZstdContext cctx = entropyCoded ? zstdContext() : ZstdContext(nullptr, ZSTD_freeCCtx); // one for every entry
  for (size_t i = 0; i < entries.size(); ++i) {
    if (!entries[i]) continue;
    const ModelChannel& t = *entries[i];
    const std::vector<size_t> dims = packedDims(t.method, g);
    if (t.method == Method::Tucker ? !tuckerConsistent(t.tucker, dims)
                                   : t.terms.dims != dims || t.terms.terms() > kMaxModelTerms || !validCodeBits(t.terms.bits))
      throw Failure(inputError({}, "tensor " + std::to_string(i), "terms do not match the grid"));
    uint64_t stored = entryFactorBytes(t, dims);
    if (entropyCoded && stored > 0) {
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
  w.put(uint32_t(0));
  w.put(checksumOffset);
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
  // Each polygon's checksum over its arrays (layout::polygonChecksum), then the index's over everything
  // before the payload, the presence and those checksums.
  const std::span<const std::byte> payload(bytes.data() + payloadOffset, payloadBytes);
  std::byte* checksums = bytes.data() + payloadOffset + checksumOffset;
  for (size_t p = 0; p < model.polygonCount(); ++p) {
    std::vector<ArraySpan> arrays;
    const auto add = [&](size_t i) {
      if (!entries[i]) return;
      const ModelChannel& t = *entries[i];
      const std::vector<size_t> dims = packedDims(t.method, g);
      const uint64_t factors = layouts[i].coded.empty() ? entryFactorBytes(t, dims) : layouts[i].coded.size();
      arrays.push_back({layouts[i].factors, factors});
      arrays.push_back({layouts[i].scales, entryScaleBytes(t, dims)});
      if (!t.dc.q.empty()) arrays.push_back({layouts[i].dc, t.dc.factored() ? factoredDcBytes(g, t.dc.factors.terms()) : g.textures() * 2});
    };
    for (size_t c = 0; c < model.channels; ++c) add(p * model.channels + c);
    if (model.hasAlpha()) add(model.tensors.size() + p);
    const uint32_t crc = polygonChecksum(payload, arrays);
    std::memcpy(checksums + p * 4, &crc, 4);
  }
  uint32_t crc = crc32(std::span<const std::byte>(bytes).first(payloadOffset));
  crc = crc32(payload.subspan(presenceOffset, presenceBytes), crc);
  crc = crc32(payload.subspan(checksumOffset, checksumBytes), crc);
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
  return std::move(bytes);
}

void writeModel(const std::filesystem::path& path, const Model& model) {
  writeFileAtomic(path, encodeModel(model));
}

Result<Model> decodeModel(std::span<const std::byte> bytes, const std::string& file) {
  Result<std::unique_ptr<ModelFile>> m = ModelFile::view(bytes, file);
  if (!m) return m.error();
  return m.value()->decodeAll();
}

Result<Model> readModel(const std::filesystem::path& path) {
  Result<std::unique_ptr<ModelFile>> m = ModelFile::open(path);
  if (!m) return m.error();
  return m.value()->decodeAll();
}

} // namespace btfx::format
