#pragma once
// The raw BTF database: what acquisition (capture/) writes and `btfx compress` reads. Polygon-major,
// so compression streams one polygon at a time; missing textures are marked missing (not zero);
// optional per-texel alpha. Byte layout, version and checksums: format/FORMATS.md.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>

#include "base/atomic_file.h"
#include "base/error.h"
#include "format/mesh.h"
#include "format/polygon_textures.h"

namespace btfx::format {

constexpr uint32_t kDatabaseVersion = 2; // 2: lattice elevation starts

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

// Reads a database safely: header, mesh and sizes are checked on open (the file's size must be exactly
// what the header implies); each polygon's checksum is checked when it is read.
class DatabaseReader {
public:
  // Failure(Input) naming the file and the field for anything malformed; nothing is allocated beyond
  // what the file's actual size supports.
  static Result<DatabaseReader> open(const std::filesystem::path& path);
  const DatabaseInfo& info() const { return info_; }
  const std::filesystem::path& path() const { return path_; }
  // Polygon i (< polygonCount); Failure(Input) if its record is corrupt.
  Result<PolygonTextures> read(size_t polygon);

private:
  std::filesystem::path path_;
  DatabaseInfo info_;
  uint64_t recordsOffset_ = 0, recordBytes_ = 0;
  std::unique_ptr<std::ifstream> in_;
};

// Bytes of one polygon record for the given info (no overflow for info within the limits).
uint64_t recordSize(const DatabaseInfo& info);

} // namespace btfx::format
