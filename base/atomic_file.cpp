#include "base/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace btfx {
namespace {

Failure ioFailure(const std::filesystem::path& target, const char* what) {
  return Failure(Error{ErrorKind::Runtime, target.string(), {}, std::string(what) + ": " + std::strerror(errno) +
                                                                    " (nothing written)"});
}

} // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : temp_(std::move(target)) {
  file_ = std::fopen(temp_.path().c_str(), "wb");
  if (!file_) throw ioFailure(temp_.target(), "cannot create a file beside it");
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_); // the Temporary removes the file
}

void AtomicFile::write(std::span<const std::byte> bytes) {
  if (!file_) throw Failure(runtimeError("AtomicFile::write after commit"));
  faultPoint("write");
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    throw ioFailure(temp_.target(), "cannot write");
}

void AtomicFile::commit() {
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) throw ioFailure(temp_.target(), "cannot write");
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) throw ioFailure(temp_.target(), "cannot write");
  temp_.commit();
}

void writeFileAtomic(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit();
}

void writeTextAtomic(const std::filesystem::path& path, std::string_view text) {
  writeFileAtomic(path, std::as_bytes(std::span(text.data(), text.size())));
}

} // namespace btfx
