#include "format/model_file.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zstd.h>

#include "format/btf_database.h"
#include "format/byte_io.h"
#include "format/crc32.h"
#include "format/model_layout.h"
#include "format/texel_lattice.h"

namespace btfx::format {
using namespace layout;
namespace {

Error bad(const std::string& file, const std::string& field, const std::string& message) {
  return inputError(file, field, message);
}

// Codes of fewer than 16 bits as the writer packs them (FORMATS.md), read back as int16 q = c 2^(16-b).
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

bool allFinite(const std::vector<float>& v) {
  return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

std::string entryField(size_t entry, size_t tensors) {
  return entry >= tensors ? "alpha entry " + std::to_string(entry - tensors) : "tensor " + std::to_string(entry);
}

} // namespace

uint32_t layout::polygonChecksum(std::span<const std::byte> payload, std::span<const ArraySpan> arrays) {
  uint32_t crc = 0;
  for (const ArraySpan& a : arrays)
    if (a.bytes > 0) crc = crc32(payload.subspan(a.offset, a.bytes), crc);
  return crc;
}

ModelFile::ModelFile() = default;

ModelFile::~ModelFile() {
  if (map_) munmap(map_, mapBytes_);
  if (fd_ >= 0) ::close(fd_);
}

Result<std::unique_ptr<ModelFile>> ModelFile::open(const std::filesystem::path& path) {
  const std::string file = path.string();
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return bad(file, {}, "cannot open");
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return bad(file, {}, "cannot read (not a regular file)");
  }
  if (uint64_t(st.st_size) > kMaxModelBytes) {
    ::close(fd);
    return bad(file, {}, "larger than any model btfx writes");
  }
  std::unique_ptr<ModelFile> m(new ModelFile());
  m->file_ = file;
  if (st.st_size > 0) {
    void* p = mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      ::close(fd);
      return bad(file, {}, "cannot map");
    }
    m->map_ = p, m->mapBytes_ = size_t(st.st_size);
    m->bytes_ = std::span<const std::byte>(static_cast<const std::byte*>(p), m->mapBytes_);
  }
  m->fd_ = fd; // kept for mapInto
  if (Error e = m->parse(); !e.message.empty()) return e;
  // What parse read (the index, or an older file's every byte for its checksum) is copied out or checked:
  // its pages need not stay resident.
  if (m->map_) madvise(m->map_, m->mapBytes_, MADV_DONTNEED);
  return m;
}

Result<std::unique_ptr<ModelFile>> ModelFile::view(std::span<const std::byte> bytes, const std::string& file) {
  std::unique_ptr<ModelFile> m(new ModelFile());
  m->file_ = file;
  m->bytes_ = bytes;
  if (Error e = m->parse(); !e.message.empty()) return e;
  return m;
}

std::unique_ptr<ModelFile> ModelFile::fromModel(const Model& model) {
  std::unique_ptr<ModelFile> m(new ModelFile());
  m->file_ = "model";
  m->owned_ = encodeModel(model, false);
  m->bytes_ = m->owned_;
  if (Error e = m->parse(); !e.message.empty()) throw Failure(e); // what encodeModel writes reads back
  return m;
}

const EntryShape& ModelFile::shape(size_t entry) const { return entries_.at(entry).shape; }

std::vector<size_t> ModelFile::entriesOf(size_t polygon) const {
  const size_t channels = info_.channels, tensors = polygonCount() * channels;
  std::vector<size_t> out;
  for (size_t c = 0; c < channels; ++c) out.push_back(polygon * channels + c);
  if (hasAlpha_) out.push_back(tensors + polygon);
  return out;
}

std::vector<ArraySpan> ModelFile::arraysOf(size_t polygon) const {
  std::vector<ArraySpan> arrays;
  for (size_t i : entriesOf(polygon)) {
    const Entry& e = entries_[i];
    if (!e.shape.stored) continue;
    arrays.push_back({e.factors, e.storedFactors});
    arrays.push_back({e.scales, e.scaleBytes});
    if (e.flags & kEntryHasDc) arrays.push_back({e.dc, e.dcBytes});
  }
  return arrays;
}

uint64_t ModelFile::polygonBytes(size_t polygon) const {
  uint64_t n = 0;
  for (const ArraySpan& a : arraysOf(polygon)) n += a.bytes;
  return n;
}

// Returns an empty message when the file is well formed.
Error ModelFile::parse() {
  const std::span<const std::byte> bytes = bytes_;
  const std::string& file = file_;
  const auto fail = [&](const std::string& field, const std::string& message) { return bad(file, field, message); };
  if (bytes.size() < kHeaderBytes + 4) return fail("header", "truncated: too short for a model");
  if (std::memcmp(bytes.data(), kMagic, 8) != 0) return fail("magic", "not a btfx compressed model");
  ByteReader r(bytes);
  r.skip(8);
  uint32_t version = 0, flags = 0, polygons = 0, vertices = 0, channels = 0, dims[5] = {}, words = 0;
  r.get(version);
  if (version < kOldestModelVersion || version > kModelVersion)
    return fail("version", "version " + std::to_string(version) + " (this btfx reads " + std::to_string(kOldestModelVersion) +
                               " to " + std::to_string(kModelVersion) + "; re-run `btfx compress`)");
  version_ = version;
  r.get(flags);
  r.get(polygons);
  r.get(vertices);
  r.get(channels);
  for (uint32_t& d : dims) r.get(d);
  Model& model = info_;
  for (float& s : model.stepDegrees) r.get(s);
  uint64_t payloadOffset = 0, payloadBytes = 0, presenceOffset = 0, checksumOffset = 0;
  uint32_t reserved100 = 0;
  r.get(payloadOffset);
  r.get(payloadBytes);
  r.get(model.viewElevationStartDeg);
  r.get(model.lightElevationStartDeg);
  r.get(presenceOffset);
  r.get(words);
  const bool checksummed = version >= kPolygonChecksumVersion;
  if (checksummed) {
    r.get(reserved100);
    r.get(checksumOffset);
  }
  if (flags & ~(kFlagAlpha | kFlagLumChroma)) return fail("flags", "unknown flags set");
  if (polygons == 0 || polygons > kMaxPolygons) return fail("polygon count", "out of range");
  if (vertices > kMaxVertices) return fail("vertex count", "out of range");
  if (channels == 0 || channels > kMaxChannels) return fail("channels", "out of range");
  if (dims[0] == 0 || dims[0] > kMaxTexels) return fail("texel count", "out of range");
  if (triangleSide(dims[0]) == 0)
    return fail("texel count", std::to_string(dims[0]) + " is not a triangle number n(n+1)/2 (the texel lattice)");
  for (size_t b = checksummed ? 112 : 100; b < kHeaderBytes; ++b)
    if (bytes[b] != std::byte{0}) return fail("header", "reserved byte " + std::to_string(b) + " is not zero");
  if (reserved100 != 0) return fail("header", "reserved byte 100 is not zero");
  for (int k = 1; k < 5; ++k)
    if (dims[k] == 0 || dims[k] > kMaxAngleSteps) return fail("angle steps", "out of range");
  model.grid = {dims[0], dims[1], dims[2], dims[3], dims[4]};
  if (model.grid.textures() > kMaxTextures) return fail("textures", "too many per polygon");
  model.channels = channels;
  if ((flags & kFlagLumChroma) && channels != 3) return fail("flags", "lum/chroma colour needs 3 channels");
  model.colourSpace = (flags & kFlagLumChroma) ? ColourSpace::LumChroma : ColourSpace::Rgb;
  if (const std::string problem = samplingProblem(model.grid, model.stepDegrees); !problem.empty())
    return fail("sampling interval", problem);
  if (!elevationStartValid(model.viewElevationStartDeg)) return fail("view elevation start", "not in [-90, 90] degrees");
  if (!elevationStartValid(model.lightElevationStartDeg)) return fail("light elevation start", "not in [-90, 90] degrees");
  if (words != model.presenceWords()) return fail("presence words", "do not match the texture count");
  // Section sizes, all bounded above, so none of these sums overflows.
  const uint64_t meshBytes = uint64_t(vertices) * 12 + uint64_t(polygons) * 12;
  const uint64_t tensors = uint64_t(polygons) * channels;
  hasAlpha_ = flags & kFlagAlpha;
  const uint64_t entries = tensors + (hasAlpha_ ? polygons : 0);
  const uint64_t tableEnd = kHeaderBytes + meshBytes + entries * kEntryBytes;
  if (tableEnd > bytes.size()) return fail("table", "truncated");
  if (payloadOffset != alignUp(tableEnd, kAlign) || payloadBytes > bytes.size() ||
      payloadOffset > bytes.size() - payloadBytes || payloadOffset + payloadBytes + 4 != bytes.size())
    return fail("payload", "size does not match the file (truncated or trailing bytes)");
  payloadOffset_ = payloadOffset;
  const std::span<const std::byte> payload = bytes.subspan(payloadOffset, payloadBytes);
  auto fits = [&](uint64_t off, uint64_t size) { return off <= payload.size() && size <= payload.size() - off; };
  const uint64_t presenceBytes = uint64_t(polygons) * words * 4;
  if (presenceOffset % 4 || !fits(presenceOffset, presenceBytes)) return fail("presence", "array outside the payload");
  const uint64_t checksumBytes = checksummed ? uint64_t(polygons) * 4 : 0;
  if (checksummed && (checksumOffset % 4 || !fits(checksumOffset, checksumBytes)))
    return fail("polygon checksums", "array outside the payload");
  uint32_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 4, 4);
  if (checksummed) { // the index: everything before the payload, the presence and the polygon checksums
    uint32_t crc = crc32(bytes.first(payloadOffset));
    crc = crc32(payload.subspan(presenceOffset, presenceBytes), crc);
    crc = crc32(payload.subspan(checksumOffset, checksumBytes), crc);
    if (crc != stored) return fail("checksum", "mismatch in the header, mesh, table or presence (corrupt file)");
  } else if (crc32(bytes.first(bytes.size() - 4)) != stored) {
    return fail("checksum", "mismatch (corrupt file)");
  }

  r.seek(kHeaderBytes);
  r.getArray(model.mesh.positions, size_t(vertices) * 3);
  r.getArray(model.mesh.indices, size_t(polygons) * 3);
  if (const std::string problem = meshProblem(model.mesh); !problem.empty()) return fail("mesh", problem);
  ByteReader pr(payload.subspan(presenceOffset, presenceBytes));
  pr.getArray(model.presence, size_t(polygons) * words);
  if (const size_t tail = model.grid.textures() % 32; tail)
    for (uint64_t p = 0; p < polygons; ++p)
      if (model.presence[(p + 1) * words - 1] >> tail)
        return fail("presence", "bits set beyond the last texture (polygon " + std::to_string(p) + ")");
  if (checksummed) {
    ByteReader cr(payload.subspan(checksumOffset, checksumBytes));
    cr.getArray(checksums_, polygons);
  }
  read_.assign(polygons, 0);
  bytesRead_ = checksummed ? payloadOffset + presenceBytes + checksumBytes + 4 : bytes.size();

  // Every array of the payload, to check that none overlaps another.
  struct Span {
    uint64_t offset, size, entry;
  };
  constexpr uint64_t kPresenceEntry = ~uint64_t(0), kChecksumEntry = ~uint64_t(0) - 1;
  std::vector<Span> arrays;
  arrays.reserve(size_t(entries) * 3 + 2);
  if (presenceBytes) arrays.push_back({presenceOffset, presenceBytes, kPresenceEntry});
  if (checksumBytes) arrays.push_back({checksumOffset, checksumBytes, kChecksumEntry});
  entries_.resize(entries);
  for (uint64_t i = 0; i < entries; ++i) {
    const bool isAlpha = i >= tensors;
    const std::string field = entryField(i, tensors);
    Entry& e = entries_[i];
    uint32_t method = 0, terms = 0, reserved = 0;
    r.get(method);
    r.get(terms);
    r.get(e.flags);
    r.get(e.iterations);
    r.get(e.factors);
    r.get(e.scales);
    r.get(e.dc);
    r.get(e.dcScale);
    r.get(reserved); // version 4: DC terms; 3: zero; 2: compression seconds, which a reader ignores
    r.get(e.residualSquared);
    r.get(e.targetSquared);
    e.dcTerms = version >= 4 && (e.flags & kEntryFactoredDc) ? reserved : 0;
    if (version >= 3 && reserved != e.dcTerms) return fail(field, "reserved word is not zero");
    if (isAlpha && e.flags == kEntryOpaque) {
      if (terms != 0) return fail(field, "an opaque polygon's entry has terms");
      continue; // not stored: the polygon's alpha is 1
    }
    if (method > uint32_t(kLastMethod)) return fail(field, "unknown method " + std::to_string(method));
    if (terms > kMaxModelTerms) return fail(field, "term count out of range");
    const uint32_t knownFlags = kEntryHasDc | (version >= 4 ? kEntryFactoredDc | kEntryDepthMask | kEntryCoded : 0);
    if (e.flags & ~knownFlags) return fail(field, "unknown flags");
    const bool factoredDc = e.flags & kEntryFactoredDc;
    if (factoredDc && (!(e.flags & kEntryHasDc) || e.dcTerms == 0 || e.dcTerms > std::min(model.grid.views(), model.grid.lights())))
      return fail(field, "factored DC terms out of range");
    if (factoredDc && e.dcScale != 0.0f) return fail(field, "a factored DC's scale is not zero");
    e.shape = {Method(method), terms, true, bool(e.flags & kEntryHasDc), {}};
    const std::vector<size_t> mdims = packedDims(e.shape.method, model.grid);
    e.bits = kDepthBits[(e.flags & kEntryDepthMask) >> kEntryDepthShift];
    if (e.bits != 16 && e.shape.method == Method::Tucker) return fail(field, "a tucker entry's factors are 16-bit");
    e.factorBytes = factorBytes(mdims, terms, e.bits);
    e.scaleBytes = scaleBytes(mdims, terms);
    e.dcBytes = factoredDc ? factoredDcBytes(model.grid, e.dcTerms) : model.grid.textures() * 2;
    if (e.shape.method == Method::Tucker) {
      uint32_t rankHeader[4] = {};
      if (e.scales % 4 || !fits(e.scales, kTuckerRankBytes)) return fail(field, "array outside the payload");
      std::memcpy(rankHeader, payload.data() + e.scales, kTuckerRankBytes);
      uint64_t ranks[3] = {rankHeader[0], rankHeader[1], rankHeader[2]};
      const bool empty = ranks[0] == 0 && ranks[1] == 0 && ranks[2] == 0;
      if (ranks[0] != terms || rankHeader[3] != 0 || (!empty && (ranks[1] == 0 || ranks[2] == 0)) || ranks[0] > mdims[0] ||
          ranks[1] > mdims[1] || ranks[2] > mdims[2])
        return fail(field, "tucker ranks out of range");
      for (size_t m = 0; m < 3; ++m) e.shape.ranks[m] = uint32_t(ranks[m]);
      e.factorBytes = tuckerFactorBytes(mdims, ranks);
      e.scaleBytes = tuckerScaleBytes(ranks);
    }
    // A coded factor block: u32 size n, then a zstd frame of n bytes that decodes to exactly factorBytes.
    e.storedFactors = e.factorBytes;
    if ((e.flags & kEntryCoded) && e.factorBytes > 0) {
      uint32_t n = 0;
      if (!fits(e.factors, 4)) return fail(field, "array outside the payload");
      std::memcpy(&n, payload.data() + e.factors, 4);
      e.storedFactors = 4 + uint64_t(n);
    } else if (e.flags & kEntryCoded) {
      return fail(field, "coded flag on an entry without factors");
    }
    if (e.flags & kEntryCoded) model.entropyCoded = true;
    if (!fits(e.factors, e.storedFactors) || e.factors % 2 || !fits(e.scales, e.scaleBytes) || e.scales % 4 ||
        ((e.flags & kEntryHasDc) && (!fits(e.dc, e.dcBytes) || e.dc % 2)))
      return fail(field, "array outside the payload");
    for (const Span a : {Span{e.factors, e.storedFactors, i}, Span{e.scales, e.scaleBytes, i},
                         Span{e.dc, (e.flags & kEntryHasDc) ? e.dcBytes : 0, i}}) {
      if (a.size == 0) continue;
      if (a.offset / kStorageWindow != (a.offset + a.size - 1) / kStorageWindow)
        return fail(field, "array straddles a 128 MiB storage window");
      arrays.push_back(a);
    }
  }
  // No two arrays share a byte (a table edited by hand or by a fault could alias factors).
  std::sort(arrays.begin(), arrays.end(), [](const Span& a, const Span& b) { return a.offset < b.offset; });
  for (size_t k = 1; k < arrays.size(); ++k)
    if (arrays[k - 1].offset + arrays[k - 1].size > arrays[k].offset) {
      const uint64_t e = std::max(arrays[k - 1].entry, arrays[k].entry);
      return fail(e == kPresenceEntry ? "presence" : e == kChecksumEntry ? "polygon checksums" : entryField(e, tensors),
                  "its arrays overlap another array in the payload");
    }
  const Problem colour = colourModeProblem(
      polygons, channels, hasAlpha_, [&](size_t i) { return entries_[i].shape.method; }, [&](size_t i) { return entries_[i].shape.terms; },
      [&](size_t p) { return entries_[tensors + p].shape.stored; });
  if (!colour.message.empty()) return fail(colour.field, colour.message);
  return {};
}

EntryPlacement ModelFile::placement(size_t i) const {
  const Entry& e = entries_.at(i);
  EntryPlacement p;
  p.factors = payloadOffset_ + e.factors;
  p.dc = payloadOffset_ + e.dc;
  p.factorsAsStored = e.shape.stored && e.shape.method != Method::Tucker && e.bits == 16 && !(e.flags & kEntryCoded);
  p.dcAsStored = e.shape.stored && (e.flags & kEntryHasDc) && !(e.flags & kEntryFactoredDc);
  return p;
}

bool ModelFile::mapInto(void* address) const {
  if (fd_ < 0 || mapBytes_ == 0) return false;
  return mmap(address, mapBytes_, PROT_READ, MAP_PRIVATE | MAP_FIXED, fd_, 0) == address;
}

Result<std::optional<ModelChannel>> ModelFile::entry(size_t i, EntryParts parts) const {
  if (i >= entries_.size()) return bad(file_, "entry " + std::to_string(i), "out of range");
  const Entry& e = entries_[i];
  const std::string field = entryField(i, polygonCount() * info_.channels);
  if (!e.shape.stored) return std::optional<ModelChannel>();
  const std::span<const std::byte> payload = bytes_.subspan(payloadOffset_, bytes_.size() - 4 - payloadOffset_);
  const Grid& g = info_.grid;
  ModelChannel t;
  t.method = e.shape.method;
  t.powerIterations = e.iterations;
  t.residualSquared = e.residualSquared;
  t.targetSquared = e.targetSquared;
  t.dc.scale = e.dcScale;
  const std::vector<size_t> mdims = packedDims(t.method, g);
  const uint32_t terms = e.shape.terms;
  std::vector<std::byte> decoded;
  // Without parts.factors the codes are left where they lie (a reader uses them in place); Tucker's are always read.
  const bool factors = parts.factors || t.method == Method::Tucker;
  if (factors && (e.flags & kEntryCoded) && e.factorBytes > 0) {
    decoded.resize(e.factorBytes);
    std::unique_ptr<ZSTD_DCtx, size_t (*)(ZSTD_DCtx*)> dctx(ZSTD_createDCtx(), ZSTD_freeDCtx);
    const size_t got = ZSTD_decompressDCtx(dctx.get(), decoded.data(), decoded.size(), payload.data() + e.factors + 4,
                                           e.storedFactors - 4);
    if (ZSTD_isError(got) || got != e.factorBytes) return bad(file_, field, "coded factors do not decode to the entry's factor block");
  }
  const std::span<const std::byte> factorBlock = decoded.empty() ? payload.subspan(e.factors, e.factorBytes) : std::span<const std::byte>(decoded);
  ByteReader f(factorBlock), s(payload.subspan(e.scales, e.scaleBytes));
  if (t.method == Method::Tucker) {
    QuantizedTucker& k = t.tucker;
    k.dims = mdims;
    k.ranks.assign(e.shape.ranks.begin(), e.shape.ranks.end());
    k.q.resize(3);
    k.scales.resize(3);
    for (size_t m = 0; m < 3; ++m) f.getArray(k.q[m], k.ranks[m] * mdims[m]);
    f.getArray(k.core, k.ranks[0] * k.ranks[1] * k.ranks[2]);
    s.skip(kTuckerRankBytes);
    for (size_t m = 0; m < 3; ++m) s.getArray(k.scales[m], k.ranks[m]);
    s.getArray(k.coreScales, k.ranks[0]);
    for (const auto& sc : k.scales)
      if (!allFinite(sc)) return bad(file_, field, "scale not finite");
    if (!allFinite(k.coreScales)) return bad(file_, field, "core scale not finite");
    t.terms.dims = mdims;
    t.terms.q.resize(3);
    t.terms.scales.resize(3);
  } else {
    t.terms.dims = mdims;
    t.terms.bits = e.bits;
    t.terms.q.resize(mdims.size());
    t.terms.scales.resize(mdims.size());
    if (!factors) {
    } else if (e.bits == 16) {
      for (size_t m = 0; m < mdims.size(); ++m) f.getArray(t.terms.q[m], size_t(terms) * mdims[m]);
    } else {
      BitReader packed(factorBlock, e.bits);
      for (size_t m = 0; m < mdims.size(); ++m) {
        t.terms.q[m].resize(size_t(terms) * mdims[m]);
        for (int16_t& v : t.terms.q[m]) v = packed.get();
      }
    }
    s.getArray(t.terms.alpha, terms);
    for (size_t m = 0; m < mdims.size(); ++m) s.getArray(t.terms.scales[m], terms);
    if (!allFinite(t.terms.alpha)) return bad(file_, field, "coefficient not finite");
    for (const auto& sc : t.terms.scales)
      if (!allFinite(sc)) return bad(file_, field, "scale not finite");
  }
  if (e.flags & kEntryFactoredDc) {
    QuantizedExpansion& dcf = t.dc.factors;
    dcf.dims = {g.views(), g.lights()};
    dcf.q.resize(2);
    dcf.scales.resize(2);
    ByteReader d(payload.subspan(e.dc, e.dcBytes));
    d.getArray(dcf.q[0], size_t(e.dcTerms) * dcf.dims[0]);
    d.getArray(dcf.q[1], size_t(e.dcTerms) * dcf.dims[1]);
    ByteReader ds(payload.subspan(e.dc + factoredDcVectorBytes(g, e.dcTerms), 12 * uint64_t(e.dcTerms)));
    ds.getArray(dcf.alpha, e.dcTerms);
    for (std::vector<float>& sc : dcf.scales) ds.getArray(sc, e.dcTerms);
    if (!allFinite(dcf.alpha)) return bad(file_, field, "DC coefficient not finite");
    for (const auto& sc : dcf.scales)
      if (!allFinite(sc)) return bad(file_, field, "DC scale not finite");
    expandDc(t.dc);
    if (!std::isfinite(t.dc.scale)) return bad(file_, field, "DC out of float range");
  } else if ((e.flags & kEntryHasDc) && parts.dc) {
    ByteReader d(payload.subspan(e.dc, e.dcBytes));
    d.getArray(t.dc.q, g.textures());
    if (!std::isfinite(t.dc.scale)) return bad(file_, field, "DC scale not finite");
  }
  return std::optional<ModelChannel>(std::move(t));
}

Result<PolygonTensors> ModelFile::polygon(size_t p) const {
  if (Result<Ok> checked = check(p); !checked) return checked.error();
  PolygonTensors out;
  for (size_t i : entriesOf(p)) {
    Result<std::optional<ModelChannel>> t = entry(i);
    if (!t) return t.error();
    if (i < polygonCount() * info_.channels) out.colour.push_back(std::move(*t.value()));
    else out.alpha = std::move(t.value());
  }
  return out;
}

uint32_t ModelFile::arrayChecksum(size_t p) const {
  return polygonChecksum(bytes_.subspan(payloadOffset_, bytes_.size() - 4 - payloadOffset_), arraysOf(p));
}

Result<Ok> ModelFile::check(size_t p) const {
  if (p >= polygonCount()) return bad(file_, "polygon " + std::to_string(p), "out of range");
  if (!checksums_.empty() && !read_[p] && arrayChecksum(p) != checksums_[p])
    return bad(file_, "polygon " + std::to_string(p), "checksum mismatch (corrupt file)");
  if (!read_[p]) bytesRead_ += checksums_.empty() ? 0 : polygonBytes(p), read_[p] = 1;
  return Ok{};
}

void ModelFile::release(size_t p) const {
  if (!map_ || p >= polygonCount()) return;
  const uint64_t page = uint64_t(sysconf(_SC_PAGESIZE));
  const auto drop = [&](uint64_t offset, uint64_t size) { // whole pages inside the array only
    const uint64_t begin = alignUp(payloadOffset_ + offset, page), end = (payloadOffset_ + offset + size) / page * page;
    if (end > begin) madvise(static_cast<std::byte*>(map_) + begin, end - begin, MADV_DONTNEED);
  };
  for (const ArraySpan& a : arraysOf(p)) drop(a.offset, a.bytes);
}

Result<Model> ModelFile::decodeAll() const {
  Model model = info_;
  model.tensors.reserve(polygonCount() * info_.channels);
  if (hasAlpha_) model.alpha.resize(polygonCount());
  for (size_t p = 0; p < polygonCount(); ++p) {
    Result<PolygonTensors> t = polygon(p);
    if (!t) return t.error();
    for (ModelChannel& c : t.value().colour) model.tensors.push_back(std::move(c));
    if (hasAlpha_) model.alpha[p] = std::move(t.value().alpha);
    release(p);
  }
  return model;
}

void resealModel(std::span<std::byte> b) {
  if (b.size() < kHeaderBytes + 4) return;
  uint32_t version = 0, polygons = 0;
  uint64_t payloadOffset = 0, presenceOffset = 0, checksumOffset = 0;
  uint32_t words = 0;
  std::memcpy(&version, b.data() + 8, 4);
  std::memcpy(&polygons, b.data() + 16, 4);
  std::memcpy(&payloadOffset, b.data() + 64, 8);
  std::memcpy(&presenceOffset, b.data() + 88, 8);
  std::memcpy(&words, b.data() + 96, 4);
  std::memcpy(&checksumOffset, b.data() + 104, 8);
  const auto put = [&](uint64_t at, uint32_t v) { std::memcpy(b.data() + at, &v, 4); };
  const uint64_t end = b.size() - 4;
  const uint64_t presenceBytes = uint64_t(polygons) * words * 4, checksumBytes = uint64_t(polygons) * 4;
  const bool indexFits = payloadOffset <= end && presenceOffset <= end - payloadOffset &&
                         presenceBytes <= end - payloadOffset - presenceOffset && checksumOffset <= end - payloadOffset &&
                         checksumBytes <= end - payloadOffset - checksumOffset;
  if (version < kPolygonChecksumVersion || !indexFits) {
    put(end, crc32(b.first(end)));
    return;
  }
  const auto indexCrc = [&] {
    uint32_t crc = crc32(b.first(payloadOffset));
    crc = crc32(b.subspan(payloadOffset + presenceOffset, presenceBytes), crc);
    return crc32(b.subspan(payloadOffset + checksumOffset, checksumBytes), crc);
  };
  put(end, indexCrc());
  std::vector<uint32_t> sums;
  if (Result<std::unique_ptr<ModelFile>> m = ModelFile::view(b)) {
    for (size_t p = 0; p < polygons; ++p) sums.push_back(m.value()->arrayChecksum(p));
  }
  for (size_t p = 0; p < sums.size(); ++p) put(payloadOffset + checksumOffset + 4 * p, sums[p]);
  put(end, indexCrc());
}

} // namespace btfx::format
