#pragma once
// The raw BTF database: what acquisition (capture/) writes and `btfx compress` reads. Polygon-major,
// so compression streams one polygon at a time; missing textures are marked missing (not zero);
// optional per-texel alpha. Byte layout, version and checksums: format/FORMATS.md.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <vector>

#include "base/atomic_file.h"
#include "base/error.h"
#include "format/mesh.h"
#include "format/polygon_textures.h"

namespace btfx::format {

constexpr uint32_t kDatabaseVersion = 3; // 3: per-texture and presence checksums; 2: lattice elevation starts
constexpr uint32_t kOldestDatabaseVersion = 2; // still read

enum class SampleFormat : uint32_t {
  U8 = 0,  // 0..255, rounded and clamped on write (an 8-bit camera)
  F32 = 1, // float32, any finite value (HDR)
};

struct DatabaseInfo {
  Grid grid;
  uint32_t channels = 3;
  SampleFormat format = SampleFormat::U8;
  bool hasAlpha = false;
  float stepDegrees[4] = {30, 30, 30, 30}; // sampling intervals: view theta, view phi, light theta, light phi
  // The lattice's first elevation (phi index 0), degrees in [-90, 90]; the defaults are the default rig's
  // (the small rig: views 0, lights -30). Azimuth (theta) index 0 is always azimuth 0.
  float viewElevationStartDeg = 0;
  float lightElevationStartDeg = -60;
  Mesh mesh;                               // polygon i is triangle i; triangleCount() = polygon count
  size_t polygonCount() const { return mesh.triangleCount(); }
};

// A lattice's first elevation must be a finite angle in [-90, 90] degrees.
inline bool elevationStartValid(float degrees) { return degrees >= -90.0f && degrees <= 90.0f; }

// Limits a reader accepts; each keeps an allocation bounded whatever the header claims.
constexpr uint32_t kMaxTexels = 1u << 16;
constexpr uint32_t kMaxAngleSteps = 1024;
constexpr uint32_t kMaxTextures = 1u << 20;
constexpr uint32_t kMaxChannels = 4;
constexpr uint32_t kMaxPolygons = 1u << 24;
constexpr uint32_t kMaxVertices = 1u << 26;
constexpr uint64_t kMaxRecordBytes = 1ull << 30; // one polygon's record

// Streams polygons into a new database through an AtomicFile: the file appears only on commit().
class DatabaseWriter {
public:
  // Throws Failure(Input) if info is inconsistent (bad mesh, zero sizes, over a limit), Runtime on I/O.
  DatabaseWriter(const std::filesystem::path& path, DatabaseInfo info);
  // Polygons must come in order 0, 1, ...; p's grid and channels must match the info.
  void write(const PolygonTextures& p);
  // The same record from 8-bit codes, for a U8 database, without the float round trip (acquisition's
  // batches hold codes): codes[(channel * textures + texture) * texels + texel], alpha[texture * texels +
  // texel] (empty without alpha). A missing texture is stored as 0 codes and 0 alpha, whatever it holds.
  void writeCodes(std::span<const uint8_t> present, std::span<const uint8_t> codes, std::span<const uint8_t> alpha);
  // Throws Failure(Input) unless every polygon was written.
  void commit();

private:
  DatabaseInfo info_;
  AtomicFile file_;
  size_t written_ = 0;
};

// One texture of a polygon, as readTexture gives it: samples [channel][texel] and alpha [texel] (empty
// without alpha), in the units PolygonTextures holds.
struct TextureSamples {
  std::vector<float> values, alpha;
};

// Reads a database safely: header, mesh and sizes are checked on open (the file's size must be exactly
// what the header implies); each polygon's checksum is checked when it is read. A version 3 database can
// also be read in parts, each checked by its own checksum: a polygon's presence flags, or one texture
// (what a renderer needs: a few textures of each polygon it draws).
class DatabaseReader {
public:
  // Failure(Input) naming the file and the field for anything malformed; nothing is allocated beyond
  // what the file's actual size supports.
  static Result<DatabaseReader> open(const std::filesystem::path& path);
  const DatabaseInfo& info() const { return info_; }
  const std::filesystem::path& path() const { return path_; }
  // Polygon i (< polygonCount); Failure(Input) if its record is corrupt.
  Result<PolygonTextures> read(size_t polygon);
  uint32_t version() const { return version_; }
  // Whether presence() and texture() read parts (version 3); otherwise they read whole records.
  bool readsParts() const { return version_ >= 3; }
  // The polygon's present flags (1 = captured), checked by the presence checksum (version 3). Safe to call
  // from several threads at once, as texture() is.
  Result<std::vector<uint8_t>> presence(size_t polygon);
  // Texture t of the polygon, checked by its checksum (version 3). Safe to call from several threads at once
  // (version 3: pread on one descriptor; a version 2 database reads whole records and is not).
  Result<TextureSamples> texture(size_t polygon, size_t texture);
  // Bytes of the file these reads took (the record part read and its checksum).
  uint64_t bytesRead() const { return bytesRead_; }

private:
  // Reads `bytes` at `offset` of the polygon's record into `out` (pread: a renderer's few hundred bytes here
  // and there, neither mapped nor read ahead); false if the file is shorter.
  bool readPart(size_t polygon, uint64_t offset, std::span<std::byte> out) const;
  struct File {
    int fd = -1;
    ~File();
  };

  std::filesystem::path path_;
  DatabaseInfo info_;
  uint32_t version_ = kDatabaseVersion;
  uint64_t recordsOffset_ = 0, recordBytes_ = 0, bytesRead_ = 0;
  std::unique_ptr<std::ifstream> in_;
  std::unique_ptr<File> part_; // version 3: the file, for parts of records
};

// Bytes of one polygon record for the given info (no overflow for info within the limits), in a database of
// the given version.
uint64_t recordSize(const DatabaseInfo& info, uint32_t version = kDatabaseVersion);

} // namespace btfx::format
