#pragma once
// Writes a file so that readers see either the old file or the whole new one, never a part:
// the bytes go to a registered temporary beside the target (base/temporary.h: removed on an exception,
// an interrupt, or by the next run if this one is killed), are flushed to disk, then renamed over it.
// Every error names the target, with the system's reason (a full disk, a file-size limit).
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "base/error.h"
#include "base/temporary.h"

namespace btfx {

class AtomicFile {
public:
  // Opens the temporary; throws Failure(Runtime) naming the target if it cannot be created.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::span<const std::byte> bytes);
  void write(const void* data, size_t size) { write({static_cast<const std::byte*>(data), size}); }
  // Flushes, fsyncs and renames onto the target. Throws Failure(Runtime) on any I/O error.
  void commit();
  const std::filesystem::path& temporaryPath() const { return temp_.path(); }

private:
  Temporary temp_;
  std::FILE* file_ = nullptr;
};

// Whole-file helpers: write bytes, or text as it is (no newline conversion), to path atomically.
void writeFileAtomic(const std::filesystem::path& path, std::span<const std::byte> bytes);
void writeTextAtomic(const std::filesystem::path& path, std::string_view text);

// Writes an output that some other library produces by file name (an image codec, a mesh writer):
// write(tempPath) must create the file; it is renamed onto target only if write returns normally.
template <typename WriteFn>
void writeViaTemporary(const std::filesystem::path& target, WriteFn&& write) {
  Temporary temp(target);
  write(temp.path());
  faultPoint("write");
  temp.commit();
}

} // namespace btfx
