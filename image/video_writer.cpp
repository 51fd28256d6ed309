#include "image/video_writer.h"

#include <cstdlib>
#include <utility>
#include <string>
#include <vector>

#include <dlfcn.h>

#include "base/error.h"
#include "base/temporary.h"
#include "image/srgb.h"
#include "image/video_module.h"

namespace btfx::image {
namespace {

// The video module (video_module.h), loaded the first time a video is written and kept.
const BtfxVideoApi& videoApi() {
  static const BtfxVideoApi* api = [] {
    const char* env = std::getenv("BTFX_VIDEO_MODULE");
    const std::string path = env && *env ? env : BTFX_VIDEO_MODULE;
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module)
      throw Failure(runtimeError("cannot load the video module " + path + " (build the btfx_video target, or set BTFX_VIDEO_MODULE): " +
                                 dlerror()));
    const auto entry = reinterpret_cast<const BtfxVideoApi* (*)()>(dlsym(module, "btfx_video_api"));
    if (!entry) throw Failure(runtimeError("the video module " + path + " has no btfx_video_api"));
    return entry();
  }();
  return *api;
}

int fourcc(char a, char b, char c, char d) { return int(a) | int(b) << 8 | int(c) << 16 | int(d) << 24; } // as OpenCV packs it

} // namespace

struct VideoWriter::Impl {
  Temporary temporary;
  void* writer = nullptr;
  std::vector<uint8_t> bgr;
  explicit Impl(const std::filesystem::path& path) : temporary(path) {}
  ~Impl() {
    if (writer) videoApi().close(writer);
  }
};

VideoWriter::VideoWriter(const std::filesystem::path& path, double fps, int width, int height) : width_(width), height_(height) {
  const std::string ext = lowerExtension(path);
  int code = 0;
  if (ext == ".mp4" || ext == ".mkv") code = fourcc('m', 'p', '4', 'v');
  else if (ext == ".avi") code = fourcc('M', 'J', 'P', 'G');
  else throw Failure(inputError(path.string(), "", "a video is written as .mp4, .mkv or .avi, not \"" + ext + "\""));
  if (!(fps > 0) || width <= 0 || height <= 0)
    throw Failure(runtimeError("VideoWriter: " + path.string() + ": fps and size must be positive"));
  if (width % 2 != 0 || height % 2 != 0)
    throw Failure(inputError(path.string(), "", "a video needs an even width and height (its codecs do), not " + std::to_string(width) +
                                                     "x" + std::to_string(height) + ": give --size"));
  impl_ = std::make_unique<Impl>(path);
  impl_->writer = videoApi().open(impl_->temporary.path().string().c_str(), code, fps, width, height);
  if (!impl_->writer)
    throw Failure(inputError(path.string(), "", "OpenCV's VideoWriter found no codec for " + ext +
                                                     " here (Debian's OpenCV writes .avi itself; .mp4 and .mkv need FFmpeg): "
                                                     "write an image sequence (--frames N -o DIR/) or try .avi"));
  impl_->bgr.resize(size_t(width) * size_t(height) * 3);
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::write(const ImageData& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw Failure(runtimeError("VideoWriter: a " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + " frame for a " +
                               std::to_string(width_) + "x" + std::to_string(height_) + " video"));
  for (int y = 0; y < height_; ++y) {
    uint8_t* row = impl_->bgr.data() + size_t(y) * size_t(width_) * 3;
    for (int x = 0; x < width_; ++x) {
      const float* p = frame.pixel(x, y); // premultiplied: over black as it is
      row[3 * x] = linearToSrgb8(p[2]), row[3 * x + 1] = linearToSrgb8(p[1]), row[3 * x + 2] = linearToSrgb8(p[0]);
    }
  }
  videoApi().write(impl_->writer, impl_->bgr.data());
  ++frames_;
}

void VideoWriter::finish() {
  videoApi().close(std::exchange(impl_->writer, nullptr));
  impl_->temporary.commit();
}

} // namespace btfx::image
