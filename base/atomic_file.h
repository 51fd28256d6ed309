#pragma once
// Writes a file so that readers see either the old file or the whole new one, never a part:
// the bytes go to "<path>.tmp-<pid>-<n>" beside the target, are flushed to disk, then renamed over it.
// A writer that is destroyed without commit() (an exception, an early return) removes its temporary.
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>

#include "base/error.h"

namespace btfx {

class AtomicFile {
public:
  // Opens the temporary; throws Failure(Runtime) naming the path if it cannot be created.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::span<const std::byte> bytes);
  void write(const void* data, size_t size) { write({static_cast<const std::byte*>(data), size}); }
  // Flushes, fsyncs and renames onto the target. Throws Failure(Runtime) on any I/O error.
  void commit();
  const std::filesystem::path& temporaryPath() const { return temp_; }

private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::FILE* file_ = nullptr;
};

// Whole-file helper: writes bytes to path atomically.
void writeFileAtomic(const std::filesystem::path& path, std::span<const std::byte> bytes);

// Writes an output that some other library produces by file name (an image codec, a mesh writer):
// write(tempPath) must create the file; it is renamed onto target only if write returns normally.
template <typename WriteFn>
void writeViaTemporary(const std::filesystem::path& target, WriteFn&& write);

std::filesystem::path temporarySibling(const std::filesystem::path& target);
void renameOver(const std::filesystem::path& from, const std::filesystem::path& to);

template <typename WriteFn>
void writeViaTemporary(const std::filesystem::path& target, WriteFn&& write) {
  const std::filesystem::path temp = temporarySibling(target);
  try {
    write(temp);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
  renameOver(temp, target);
}

} // namespace btfx
