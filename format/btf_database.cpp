#include "format/btf_database.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

#include "format/byte_io.h"
#include "format/crc32.h"
#include "format/texel_lattice.h"

namespace btfx::format {
namespace {

constexpr char kMagic[8] = {'B', 'T', 'F', 'X', 'R', 'A', 'W', '\0'};
constexpr size_t kHeaderBytes = 128;
constexpr uint32_t kFlagAlpha = 1;

std::string infoProblem(const DatabaseInfo& i) {
  const Grid& g = i.grid;
  if (g.texels == 0 || g.texels > kMaxTexels) return "texel count out of range";
  if (triangleSide(g.texels) == 0) return "texel count is not a triangle number n(n+1)/2";
  for (size_t n : {g.viewTheta, g.viewPhi, g.lightTheta, g.lightPhi})
    if (n == 0 || n > kMaxAngleSteps) return "angle step count out of range";
  if (g.textures() > kMaxTextures) return "too many textures per polygon";
  if (i.channels == 0 || i.channels > kMaxChannels) return "channel count out of range";
  if (i.polygonCount() == 0 || i.polygonCount() > kMaxPolygons) return "polygon count out of range";
  if (i.mesh.vertexCount() > kMaxVertices) return "too many vertices";
  if (recordSize(i) > kMaxRecordBytes) return "polygon record too large";
  if (const std::string problem = samplingProblem(g, i.stepDegrees); !problem.empty()) return problem;
  if (!elevationStartValid(i.viewElevationStartDeg) || !elevationStartValid(i.lightElevationStartDeg))
    return "elevation start not in [-90, 90]";
  if (i.format != SampleFormat::U8 && i.format != SampleFormat::F32) return "unknown sample format";
  return meshProblem(i.mesh);
}

size_t presentBytes(const Grid& g) { return (g.textures() + 3) / 4 * 4; }

// Where the parts of a record lie (FORMATS.md), from the record's start.
struct RecordLayout {
  uint64_t samples = 0, sampleBytes = 1, alpha = 0, checksums = 0, presenceChecksum = 0, end = 0;
  explicit RecordLayout(const DatabaseInfo& i, uint32_t version = kDatabaseVersion) {
    const Grid& g = i.grid;
    samples = presentBytes(g);
    sampleBytes = i.format == SampleFormat::U8 ? 1 : 4;
    alpha = samples + uint64_t(i.channels) * g.textures() * g.texels * sampleBytes;
    checksums = (alpha + (i.hasAlpha ? uint64_t(g.textures()) * g.texels : 0) + 3) / 4 * 4;
    presenceChecksum = checksums + (version >= 3 ? 4 * uint64_t(g.textures()) : 0);
    end = presenceChecksum + (version >= 3 ? 4 : 0) + 4; // the record's checksum last
  }
};

// Texture t's checksum (version 3): its samples in every channel, then its alpha.
uint32_t textureChecksum(std::span<const std::byte> record, const DatabaseInfo& info, const RecordLayout& l, size_t t) {
  const Grid& g = info.grid;
  const uint64_t n = g.texels * l.sampleBytes;
  uint32_t crc = 0;
  for (size_t c = 0; c < info.channels; ++c) crc = crc32(record.subspan(l.samples + (c * g.textures() + t) * n, n), crc);
  if (info.hasAlpha) crc = crc32(record.subspan(l.alpha + t * g.texels, g.texels), crc);
  return crc;
}

// Fills a written record's checksums: every texture's, the presence flags', then the record's.
void sealRecord(std::span<std::byte> record, const DatabaseInfo& info) {
  const RecordLayout l(info);
  const auto put = [&](uint64_t at, uint32_t v) { std::memcpy(record.data() + at, &v, 4); };
  for (size_t t = 0; t < info.grid.textures(); ++t) put(l.checksums + 4 * t, textureChecksum(record, info, l, t));
  put(l.presenceChecksum, crc32(record.first(l.samples)));
  put(l.end - 4, crc32(record.first(l.end - 4)));
}

std::vector<std::byte> headerBytes(const DatabaseInfo& i) {
  ByteWriter w;
  w.putArray(std::span<const char>(kMagic, 8));
  w.put(kDatabaseVersion);
  w.put(uint32_t(i.hasAlpha ? kFlagAlpha : 0));
  w.put(uint32_t(i.format));
  w.put(i.channels);
  for (size_t n : {i.grid.texels, i.grid.viewTheta, i.grid.viewPhi, i.grid.lightTheta, i.grid.lightPhi})
    w.put(uint32_t(n));
  w.put(uint32_t(i.polygonCount()));
  w.put(uint32_t(i.mesh.vertexCount()));
  for (float s : i.stepDegrees) w.put(s);
  w.put(i.viewElevationStartDeg);
  w.put(i.lightElevationStartDeg);
  while (w.size() < kHeaderBytes) w.put(uint8_t(0)); // reserved, then the CRC at 124
  w.putArray(std::span<const float>(i.mesh.positions));
  w.putArray(std::span<const uint32_t>(i.mesh.indices));
  return std::move(w.bytes());
}

uint32_t headerCrc(std::span<const std::byte> headerAndMesh) {
  // The CRC field itself (bytes 124..127) is not covered.
  return crc32(headerAndMesh.subspan(kHeaderBytes), crc32(headerAndMesh.first(kHeaderBytes - 4)));
}

} // namespace

uint64_t recordSize(const DatabaseInfo& i, uint32_t version) { return RecordLayout(i, version).end; }

DatabaseReader::File::~File() {
  if (fd >= 0) ::close(fd);
}

DatabaseWriter::DatabaseWriter(const std::filesystem::path& path, DatabaseInfo info)
    : info_(std::move(info)), file_(path) {
  if (const std::string problem = infoProblem(info_); !problem.empty())
    throw Failure(inputError(path.string(), "header", problem));
  std::vector<std::byte> bytes = headerBytes(info_);
  const uint32_t crc = headerCrc(bytes);
  std::memcpy(bytes.data() + kHeaderBytes - 4, &crc, 4);
  file_.write(bytes);
}

void DatabaseWriter::write(const PolygonTextures& p) {
  const Grid& g = info_.grid;
  const std::string where = "polygon " + std::to_string(written_);
  if (written_ >= info_.polygonCount()) throw Failure(inputError({}, where, "more polygons than the mesh has"));
  if (p.grid.texels != g.texels || p.grid.textures() != g.textures() || p.channels != info_.channels ||
      p.values.size() != info_.channels * g.textures() * g.texels || p.present.size() != g.textures())
    throw Failure(inputError({}, where, "textures do not match the database's grid"));
  if (info_.hasAlpha != !p.alpha.empty() || (info_.hasAlpha && p.alpha.size() != g.textures() * g.texels))
    throw Failure(inputError({}, where, "alpha does not match the database"));
  ByteWriter w;
  for (uint8_t present : p.present) w.put(uint8_t(present ? 1 : 0));
  w.padTo(4);
  for (size_t c = 0; c < info_.channels; ++c)
    for (size_t t = 0; t < g.textures(); ++t)
      for (size_t i = 0; i < g.texels; ++i) {
        const float v = p.present[t] ? p.values[(c * g.textures() + t) * g.texels + i] : 0.0f;
        if (!std::isfinite(v)) throw Failure(inputError({}, where, "sample is not finite"));
        if (info_.format == SampleFormat::U8) w.put(uint8_t(std::clamp(std::round(v), 0.0f, 255.0f)));
        else w.put(v);
      }
  if (info_.hasAlpha)
    for (float a : p.alpha) w.put(uint8_t(std::clamp(std::round(a * 255.0f), 0.0f, 255.0f)));
  std::vector<std::byte>& record = w.bytes();
  record.resize(recordSize(info_), std::byte{0}); // padding, then the checksums
  sealRecord(record, info_);
  file_.write(record);
  ++written_;
}

void DatabaseWriter::writeCodes(std::span<const uint8_t> present, std::span<const uint8_t> codes,
                                std::span<const uint8_t> alpha) {
  const Grid& g = info_.grid;
  const size_t T = g.textures(), n = g.texels, C = info_.channels;
  const std::string where = "polygon " + std::to_string(written_);
  if (written_ >= info_.polygonCount()) throw Failure(inputError({}, where, "more polygons than the mesh has"));
  if (info_.format != SampleFormat::U8 || present.size() != T || codes.size() != C * T * n ||
      alpha.size() != (info_.hasAlpha ? T * n : 0))
    throw Failure(inputError({}, where, "codes do not match the database's grid, sample format or alpha"));
  const RecordLayout l(info_);
  std::vector<std::byte> record(l.end, std::byte{0});
  auto* out = reinterpret_cast<uint8_t*>(record.data());
  for (size_t t = 0; t < T; ++t) out[t] = present[t] ? 1 : 0;
  uint8_t* samples = out + l.samples;
  for (size_t c = 0; c < C; ++c)
    for (size_t t = 0; t < T; ++t)
      if (present[t]) std::memcpy(samples + (c * T + t) * n, codes.data() + (c * T + t) * n, n);
  uint8_t* a = samples + C * T * n;
  if (!alpha.empty())
    for (size_t t = 0; t < T; ++t)
      if (present[t]) std::memcpy(a + t * n, alpha.data() + t * n, n);
  sealRecord(record, info_);
  file_.write(record);
  ++written_;
}

void DatabaseWriter::commit() {
  if (written_ != info_.polygonCount())
    throw Failure(inputError({}, "polygons", "wrote " + std::to_string(written_) + " of " +
                                                 std::to_string(info_.polygonCount())));
  file_.commit();
}

Result<DatabaseReader> DatabaseReader::open(const std::filesystem::path& path) {
  const std::string file = path.string();
  auto in = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*in) return inputError(file, {}, "cannot open");
  std::error_code ec;
  const uint64_t fileSize = std::filesystem::file_size(path, ec);
  if (ec) return inputError(file, {}, "cannot read its size");
  std::vector<std::byte> head(kHeaderBytes);
  if (fileSize < kHeaderBytes || !in->read(reinterpret_cast<char*>(head.data()), kHeaderBytes))
    return inputError(file, "header", "truncated: shorter than the 128-byte header");
  if (std::memcmp(head.data(), kMagic, 8) != 0) return inputError(file, "magic", "not a btfx raw BTF database");
  ByteReader r(head);
  r.skip(8);
  uint32_t version = 0, flags = 0, format = 0, channels = 0, dims[5] = {}, polygons = 0, vertices = 0;
  r.get(version);
  if (version < kOldestDatabaseVersion || version > kDatabaseVersion)
    return inputError(file, "version",
                      "version " + std::to_string(version) + " (this btfx reads " + std::to_string(kOldestDatabaseVersion) +
                          " to " + std::to_string(kDatabaseVersion) + "; re-run `btfx acquire`)");
  r.get(flags);
  r.get(format);
  r.get(channels);
  for (uint32_t& d : dims) r.get(d);
  r.get(polygons);
  r.get(vertices);
  DatabaseInfo info;
  for (float& s : info.stepDegrees) r.get(s);
  r.get(info.viewElevationStartDeg);
  r.get(info.lightElevationStartDeg);
  if (flags & ~kFlagAlpha) return inputError(file, "flags", "unknown flags set");
  if (format > 1) return inputError(file, "sample format", "unknown sample format " + std::to_string(format));
  info.hasAlpha = flags & kFlagAlpha;
  info.format = SampleFormat(format);
  info.channels = channels;
  info.grid = {dims[0], dims[1], dims[2], dims[3], dims[4]};
  // Bound every count before anything is allocated from it.
  if (polygons == 0 || polygons > kMaxPolygons) return inputError(file, "polygon count", "out of range");
  if (vertices > kMaxVertices) return inputError(file, "vertex count", "out of range");
  if (dims[0] == 0 || dims[0] > kMaxTexels) return inputError(file, "texel count", "out of range");
  if (triangleSide(dims[0]) == 0)
    return inputError(file, "texel count", std::to_string(dims[0]) + " is not a triangle number n(n+1)/2 (the texel lattice)");
  for (int k = 1; k < 5; ++k)
    if (dims[k] == 0 || dims[k] > kMaxAngleSteps) return inputError(file, "angle steps", "out of range");
  for (size_t b = 76; b < kHeaderBytes - 4; ++b)
    if (head[b] != std::byte{0}) return inputError(file, "header", "reserved byte " + std::to_string(b) + " is not zero");
  if (info.grid.textures() > kMaxTextures) return inputError(file, "textures", "too many textures per polygon");
  if (channels == 0 || channels > kMaxChannels) return inputError(file, "channels", "out of range");
  const uint64_t meshBytes = uint64_t(vertices) * 12 + uint64_t(polygons) * 12;
  info.mesh.indices.resize(0);
  DatabaseInfo sizing = info;
  sizing.mesh.indices.assign(3, 0); // recordSize needs no mesh
  const uint64_t record = recordSize(sizing, version);
  if (record > kMaxRecordBytes) return inputError(file, "header", "polygon record too large");
  const uint64_t expected = kHeaderBytes + meshBytes + record * polygons;
  if (fileSize < expected) return inputError(file, "size", "truncated: " + std::to_string(fileSize) + " bytes, header implies " + std::to_string(expected));
  if (fileSize > expected) return inputError(file, "size", "trailing bytes after the last polygon");

  std::vector<std::byte> all(kHeaderBytes + meshBytes);
  std::memcpy(all.data(), head.data(), kHeaderBytes);
  if (!in->read(reinterpret_cast<char*>(all.data() + kHeaderBytes), std::streamsize(meshBytes)))
    return inputError(file, "mesh", "truncated");
  uint32_t storedCrc = 0;
  std::memcpy(&storedCrc, head.data() + kHeaderBytes - 4, 4);
  if (headerCrc(all) != storedCrc) return inputError(file, "header", "checksum mismatch (corrupt header or mesh)");
  ByteReader m(std::span<const std::byte>(all).subspan(kHeaderBytes));
  m.getArray(info.mesh.positions, size_t(vertices) * 3);
  m.getArray(info.mesh.indices, size_t(polygons) * 3);
  if (const std::string problem = samplingProblem(info.grid, info.stepDegrees); !problem.empty())
    return inputError(file, "sampling interval", problem);
  if (!elevationStartValid(info.viewElevationStartDeg))
    return inputError(file, "view elevation start", "not in [-90, 90] degrees");
  if (!elevationStartValid(info.lightElevationStartDeg))
    return inputError(file, "light elevation start", "not in [-90, 90] degrees");
  if (const std::string problem = meshProblem(info.mesh); !problem.empty()) return inputError(file, "mesh", problem);

  DatabaseReader reader;
  reader.path_ = path;
  reader.info_ = std::move(info);
  reader.recordsOffset_ = kHeaderBytes + meshBytes;
  reader.recordBytes_ = record;
  reader.version_ = version;
  reader.in_ = std::move(in);
  if (version >= 3) { // parts of records are read by pread
    reader.part_ = std::make_unique<File>();
    reader.part_->fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (reader.part_->fd < 0) return inputError(file, {}, "cannot open");
  }
  return reader;
}

bool DatabaseReader::readPart(size_t polygon, uint64_t offset, std::span<std::byte> out) const {
  const uint64_t at = recordsOffset_ + polygon * recordBytes_ + offset;
  size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::pread(part_->fd, out.data() + done, out.size() - done, off_t(at + done));
    if (n <= 0) return false;
    done += size_t(n);
  }
  return true;
}

Result<std::vector<uint8_t>> DatabaseReader::presence(size_t polygon) {
  const std::string file = path_.string(), where = "polygon " + std::to_string(polygon);
  if (polygon >= info_.polygonCount()) return inputError(file, where, "no such polygon");
  if (!readsParts()) {
    Result<PolygonTextures> p = read(polygon);
    if (!p) return p.error();
    return std::move(p.value().present);
  }
  const RecordLayout l(info_, version_);
  std::vector<std::byte> flags(l.samples);
  uint32_t stored = 0;
  if (!readPart(polygon, 0, flags) || !readPart(polygon, l.presenceChecksum, std::as_writable_bytes(std::span(&stored, 1))))
    return inputError(file, where, "truncated record");
  std::atomic_ref<uint64_t>(bytesRead_) += l.samples + 4;
  if (crc32(flags) != stored) return inputError(file, where, "presence checksum mismatch (corrupt record)");
  std::vector<uint8_t> present(info_.grid.textures());
  std::memcpy(present.data(), flags.data(), present.size());
  for (uint8_t v : present)
    if (v > 1) return inputError(file, where, "present flag neither 0 nor 1");
  return present;
}

Result<TextureSamples> DatabaseReader::texture(size_t polygon, size_t t) {
  const std::string file = path_.string(), where = "polygon " + std::to_string(polygon);
  const Grid& g = info_.grid;
  if (polygon >= info_.polygonCount() || t >= g.textures()) return inputError(file, where, "no such polygon or texture");
  TextureSamples out;
  if (!readsParts()) {
    Result<PolygonTextures> p = read(polygon);
    if (!p) return p.error();
    for (size_t c = 0; c < info_.channels; ++c) {
      const auto from = p.value().values.begin() + ptrdiff_t((c * g.textures() + t) * g.texels);
      out.values.insert(out.values.end(), from, from + ptrdiff_t(g.texels));
    }
    if (info_.hasAlpha) out.alpha.assign(p.value().alpha.begin() + ptrdiff_t(t * g.texels), p.value().alpha.begin() + ptrdiff_t((t + 1) * g.texels));
    return out;
  }
  const RecordLayout l(info_, version_);
  // The texture's spans, one per channel and its alpha, gathered as textureChecksum reads them.
  const uint64_t n = g.texels * l.sampleBytes;
  std::vector<std::byte> parts(info_.channels * n + (info_.hasAlpha ? g.texels : 0));
  uint32_t stored = 0;
  bool read = readPart(polygon, l.checksums + 4 * t, std::as_writable_bytes(std::span(&stored, 1)));
  for (size_t c = 0; c < info_.channels && read; ++c)
    read = readPart(polygon, l.samples + (c * g.textures() + t) * n, std::span(parts).subspan(c * n, n));
  if (read && info_.hasAlpha) read = readPart(polygon, l.alpha + t * g.texels, std::span(parts).subspan(info_.channels * n, g.texels));
  if (!read) return inputError(file, where, "truncated record");
  std::atomic_ref<uint64_t>(bytesRead_) += parts.size() + 4; // readers on several threads
  if (crc32(parts) != stored) return inputError(file, where, "texture " + std::to_string(t) + ": checksum mismatch (corrupt record)");
  out.values.resize(info_.channels * g.texels);
  for (size_t c = 0; c < info_.channels; ++c) {
    const std::byte* at = parts.data() + c * n;
    for (size_t i = 0; i < g.texels; ++i) {
      float v = 0;
      if (info_.format == SampleFormat::U8) v = float(std::to_integer<uint8_t>(at[i]));
      else std::memcpy(&v, at + 4 * i, 4);
      if (!std::isfinite(v)) return inputError(file, where, "sample is not finite");
      out.values[c * g.texels + i] = v;
    }
  }
  if (info_.hasAlpha) {
    out.alpha.resize(g.texels);
    for (size_t i = 0; i < g.texels; ++i) out.alpha[i] = float(std::to_integer<uint8_t>(parts[info_.channels * n + i])) / 255.0f;
  }
  return out;
}

Result<PolygonTextures> DatabaseReader::read(size_t polygon) {
  const std::string file = path_.string(), where = "polygon " + std::to_string(polygon);
  if (polygon >= info_.polygonCount()) return inputError(file, where, "no such polygon");
  std::vector<std::byte> bytes(recordBytes_);
  in_->clear();
  in_->seekg(std::streamoff(recordsOffset_ + polygon * recordBytes_));
  if (!in_->read(reinterpret_cast<char*>(bytes.data()), std::streamsize(recordBytes_)))
    return inputError(file, where, "truncated record");
  bytesRead_ += recordBytes_;
  uint32_t stored = 0;
  std::memcpy(&stored, bytes.data() + recordBytes_ - 4, 4);
  if (crc32(std::span<const std::byte>(bytes).first(recordBytes_ - 4)) != stored)
    return inputError(file, where, "checksum mismatch (corrupt record)");
  const Grid& g = info_.grid;
  PolygonTextures p;
  p.grid = g;
  p.channels = info_.channels;
  ByteReader r(bytes);
  std::vector<uint8_t> present;
  r.getArray(present, g.textures());
  for (uint8_t v : present)
    if (v > 1) return inputError(file, where, "present flag neither 0 nor 1");
  p.present = std::move(present);
  r.seek(presentBytes(g));
  const size_t samples = info_.channels * g.textures() * g.texels;
  if (info_.format == SampleFormat::U8) {
    std::vector<uint8_t> raw;
    r.getArray(raw, samples);
    p.values.assign(raw.begin(), raw.end());
  } else {
    r.getArray(p.values, samples);
    for (float v : p.values)
      if (!std::isfinite(v)) return inputError(file, where, "sample is not finite");
  }
  // A missing texture's samples are zero (FORMATS.md); anything else is a corrupt or hand-made record.
  for (size_t c = 0; c < info_.channels; ++c)
    for (size_t t = 0; t < g.textures(); ++t)
      if (!p.present[t])
        for (size_t i = 0; i < g.texels; ++i)
          if (p.values[(c * g.textures() + t) * g.texels + i] != 0.0f)
            return inputError(file, where, "texture " + std::to_string(t) + " is missing but its samples are not zero");
  if (info_.hasAlpha) {
    std::vector<uint8_t> raw;
    r.getArray(raw, g.textures() * g.texels);
    p.alpha.resize(raw.size());
    for (size_t i = 0; i < raw.size(); ++i) p.alpha[i] = float(raw[i]) / 255.0f;
  }
  return p;
}

} // namespace btfx::format
