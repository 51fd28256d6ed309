#include "acquire/texture_spill.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include "base/error.h"

namespace btfx::acquire {
namespace {

std::filesystem::path spillTarget(const std::filesystem::path& output) {
  std::filesystem::path p = output;
  p += ".spill";
  return p;
}

[[noreturn]] void ioFailure(const std::filesystem::path& path, const char* what) {
  throw Failure(runtimeError(path.string() + ": " + what + " the texture spill file failed: " + std::strerror(errno) +
                             " (it needs about the database's size on the output's disk; --memory-mb large enough "
                             "for one batch avoids it)"));
}

} // namespace

TextureSpill::TextureSpill(const std::filesystem::path& output, size_t polygons, size_t recordBytes)
    : temp_(spillTarget(output)), polygons_(polygons), recordBytes_(recordBytes) {
  fd_ = ::open(temp_.path().c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd_ < 0) ioFailure(temp_.path(), "creating");
}

TextureSpill::~TextureSpill() {
  if (fd_ >= 0) ::close(fd_);
}

size_t TextureSpill::reserveView(std::span<const uint8_t> usable, std::span<const size_t> textures) {
  View v;
  v.rank.resize(polygons_ + 1, 0);
  for (size_t p = 0; p < polygons_; ++p) v.rank[p + 1] = v.rank[p] + (usable[p] ? 1 : 0);
  v.textures.assign(textures.begin(), textures.end());
  const uint64_t bytes = uint64_t(v.rank.back()) * recordBytes_;
  for (size_t i = 0; i < textures.size(); ++i) {
    v.offsets.push_back(end_);
    end_ += bytes;
  }
  views_.push_back(std::move(v));
  return views_.size() - 1;
}

void TextureSpill::write(size_t view, size_t texture, std::span<const uint8_t> records) {
  const View& v = views_[view];
  size_t i = 0;
  while (i < v.textures.size() && v.textures[i] != texture) ++i;
  if (i == v.textures.size() || records.size() != size_t(v.rank.back()) * recordBytes_)
    throw Failure(runtimeError("texture spill: texture " + std::to_string(texture) + " does not belong to view " +
                               std::to_string(view) + " or has the wrong size (a btfx bug)"));
  uint64_t offset = v.offsets[i];
  const uint8_t* data = records.data();
  size_t left = records.size();
  while (left > 0) {
    const ssize_t n = ::pwrite(fd_, data, left, off_t(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ioFailure(temp_.path(), "writing");
    data += n;
    left -= size_t(n);
    offset += uint64_t(n);
  }
}

void TextureSpill::readRange(uint64_t offset, std::span<uint8_t> out) {
  uint8_t* data = out.data();
  size_t left = out.size();
  while (left > 0) {
    const ssize_t n = ::pread(fd_, data, left, off_t(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) errno = EIO; // shorter than written: the file was changed under us
    if (n <= 0) ioFailure(temp_.path(), "reading");
    data += n;
    left -= size_t(n);
    offset += uint64_t(n);
  }
}

} // namespace btfx::acquire
