#include "base/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace btfx {
namespace {

std::atomic<unsigned> gCounter{0};

Failure ioFailure(const std::filesystem::path& path, const char* what) {
  return Failure(Error{ErrorKind::Runtime, path.string(), {}, std::string(what) + ": " + std::strerror(errno)});
}

} // namespace

std::filesystem::path temporarySibling(const std::filesystem::path& target) {
  // The extension is kept last so that libraries choosing a codec by extension (OpenCV, OpenEXR) still can.
  std::filesystem::path temp = target;
  temp.replace_filename(target.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                        std::to_string(gCounter++) + target.extension().string());
  return temp;
}

void renameOver(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec) {
    std::filesystem::remove(from, ec);
    throw Failure(Error{ErrorKind::Runtime, to.string(), {}, "cannot rename the finished file into place"});
  }
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)), temp_(temporarySibling(target_)) {
  file_ = std::fopen(temp_.c_str(), "wb");
  if (!file_) throw ioFailure(temp_, "cannot create");
}

AtomicFile::~AtomicFile() {
  if (file_) {
    std::fclose(file_);
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
  }
}

void AtomicFile::write(std::span<const std::byte> bytes) {
  if (!file_) throw Failure(runtimeError("AtomicFile::write after commit"));
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    throw ioFailure(temp_, "cannot write");
}

void AtomicFile::commit() {
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) throw ioFailure(temp_, "cannot flush");
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) {
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
    throw ioFailure(temp_, "cannot close");
  }
  renameOver(temp_, target_);
}

void writeFileAtomic(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit();
}

} // namespace btfx
