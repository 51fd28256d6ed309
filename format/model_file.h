#pragma once
// A compressed model file read polygon by polygon: open() maps the file and checks its header, mesh,
// tensor table and presence (every count, offset and size, and that no two arrays overlap) without
// reading the payload; polygon() decodes one polygon's tensors when they are first needed. A version 5
// file checks each polygon's checksum when that polygon is read, so opening a 400 MB model reads about
// 2 MB and a frame reads only what it draws; older versions check their whole-file checksum on open.
// decodeModel / readModel (model_format.h) are this reader decoding every polygon. Byte layout:
// format/FORMATS.md. Not thread-safe.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "base/error.h"
#include "format/model_format.h"
#include "format/model_layout.h"

namespace btfx::format {

// What the table says of one entry, known without reading its arrays.
struct EntryShape {
  Method method = Method::Tpe3;
  uint32_t terms = 0;              // K (tucker: r0)
  bool stored = false;             // false: an opaque polygon's alpha entry (no arrays, alpha 1)
  bool dc = false;                 // it has a DC part
  std::array<uint32_t, 3> ranks{}; // tucker only
};

// Where an entry's arrays lie in the file, and which of them a reader can use as they lie: 16-bit factor
// codes, uncoded (not Tucker), and a dense DC.
struct EntryPlacement {
  uint64_t factors = 0, dc = 0; // byte offsets from the file's start
  bool factorsAsStored = false, dcAsStored = false;
};

// What of an entry to decode: a reader that uses the factors or the DC as they lie in the file leaves them out.
struct EntryParts {
  bool factors = true, dc = true;
};

// One polygon's tensors: its colour channels, and its alpha where the model has alpha and the polygon is
// not opaque.
struct PolygonTensors {
  std::vector<ModelChannel> colour;
  std::optional<ModelChannel> alpha;
};

class ModelFile {
public:
  // Maps the file; Failure-free: an Input error naming the file and the field for anything malformed.
  static Result<std::unique_ptr<ModelFile>> open(const std::filesystem::path& path);
  // Reads from bytes the caller keeps alive as long as the ModelFile.
  static Result<std::unique_ptr<ModelFile>> view(std::span<const std::byte> bytes, const std::string& file = "model");
  // A model in memory, encoded (uncoded factors) into bytes the ModelFile owns: the engine reads every
  // model through one reader.
  static std::unique_ptr<ModelFile> fromModel(const Model& model);
  ~ModelFile();
  ModelFile(const ModelFile&) = delete;
  ModelFile& operator=(const ModelFile&) = delete;

  const std::string& file() const { return file_; }
  uint32_t version() const { return version_; }
  // Everything but the tensors: grid, channels, colour space, intervals, elevation starts, mesh and
  // presence. Its tensors and alpha are empty; shape() and polygon() give them.
  const Model& info() const { return info_; }
  bool hasAlpha() const { return hasAlpha_; }
  size_t polygonCount() const { return info_.polygonCount(); }
  // Entry p * channels + c is polygon p's colour channel c; polygons * channels + p its alpha (hasAlpha()).
  size_t entryCount() const { return entries_.size(); }
  const EntryShape& shape(size_t entry) const;
  // Bytes of the file the polygon's arrays take.
  uint64_t polygonBytes(size_t polygon) const;
  // Bytes of the file read so far: on open (the index; all of an older version's file, for its checksum),
  // and each polygon's arrays the first time it is decoded.
  uint64_t bytesRead() const { return bytesRead_; }

  // Decodes the polygon's tensors; the first time (version 5), checks its checksum. An Input error naming
  // the file and the tensor if anything in them is corrupt.
  Result<PolygonTensors> polygon(size_t polygon) const;
  // The checksum of the polygon's arrays (version 5; older versions were checked on open), the first time.
  Result<Ok> check(size_t polygon) const;
  // The checksum the polygon's arrays have as they are now (version 5; check() compares it with the stored one).
  uint32_t arrayChecksum(size_t polygon) const;
  // One entry, decoded in part (check() its polygon first); nullopt for an opaque polygon's alpha.
  Result<std::optional<ModelChannel>> entry(size_t entry, EntryParts parts = {}) const;
  EntryPlacement placement(size_t entry) const;
  // A mapped file (open()): maps the whole file again, read only, at `address` (page aligned, mappedBytes()
  // of address space the caller has reserved), so the bytes this reader checks can be used in place by
  // another reader of the same address space. False for bytes in memory or if the mapping fails.
  bool mapInto(void* address) const;
  size_t mappedBytes() const { return mapBytes_; }
  // Lets the kernel drop the mapped pages of the polygon's arrays (a mapped file only): what was decoded
  // from them need not stay resident twice. Reading the polygon again maps them back in.
  void release(size_t polygon) const;
  // Every polygon decoded: the whole model (what readModel returns).
  Result<Model> decodeAll() const;

private:
  // The table's fields of one entry, checked on open; offsets from the payload's start.
  struct Entry {
    EntryShape shape;
    uint32_t flags = 0, bits = 16, dcTerms = 0, iterations = 0;
    uint64_t factors = 0, storedFactors = 0, factorBytes = 0; // stored: coded size; factorBytes: as decoded
    uint64_t scales = 0, scaleBytes = 0, dc = 0, dcBytes = 0;
    float dcScale = 0;
    double residualSquared = 0, targetSquared = 0;
  };

  ModelFile();
  Error parse();
  // The polygon's entries, colour then alpha.
  std::vector<size_t> entriesOf(size_t polygon) const;
  // Its arrays as stored, in checksum order (layout::polygonChecksum).
  std::vector<layout::ArraySpan> arraysOf(size_t polygon) const;

  std::string file_;
  std::span<const std::byte> bytes_;
  std::vector<std::byte> owned_;  // fromModel's bytes
  void* map_ = nullptr;           // open()'s mapping
  int fd_ = -1;                   // and its file, for mapInto
  size_t mapBytes_ = 0;
  uint32_t version_ = 0;
  Model info_;
  bool hasAlpha_ = false;
  uint64_t payloadOffset_ = 0;
  std::vector<Entry> entries_;
  std::vector<uint32_t> checksums_;     // version 5: per polygon
  mutable std::vector<uint8_t> read_; // polygons decoded (and their checksum checked) at least once
  mutable uint64_t bytesRead_ = 0;
};

// Recomputes the checksums of model bytes edited in place, as a hostile writer would: the whole-file one of a
// version 2-4 file; a version 5 file's polygon checksums (where its index still parses) and its index's. For
// tests and fuzzing, which must reach the checks behind the checksums.
void resealModel(std::span<std::byte> bytes);

} // namespace btfx::format
