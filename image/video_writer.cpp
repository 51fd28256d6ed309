#include "image/video_writer.h"

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "base/error.h"
#include "base/temporary.h"
#include "image/srgb.h"

namespace btfx::image {

struct VideoWriter::Impl {
  Temporary temporary;
  cv::VideoWriter writer;
  cv::Mat bgr;
  explicit Impl(const std::filesystem::path& path) : temporary(path) {}
};

VideoWriter::VideoWriter(const std::filesystem::path& path, double fps, int width, int height) : width_(width), height_(height) {
  const std::string ext = lowerExtension(path);
  int fourcc = 0;
  if (ext == ".mp4" || ext == ".mkv") fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  else if (ext == ".avi") fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  else throw Failure(inputError(path.string(), "", "a video is written as .mp4, .mkv or .avi, not \"" + ext + "\""));
  if (!(fps > 0) || width <= 0 || height <= 0)
    throw Failure(runtimeError("VideoWriter: " + path.string() + ": fps and size must be positive"));
  if (width % 2 != 0 || height % 2 != 0)
    throw Failure(inputError(path.string(), "", "a video needs an even width and height (its codecs do), not " + std::to_string(width) +
                                                     "x" + std::to_string(height) + ": give --size"));
  impl_ = std::make_unique<Impl>(path);
  impl_->writer.open(impl_->temporary.path().string(), fourcc, fps, cv::Size(width, height), true);
  if (!impl_->writer.isOpened())
    throw Failure(inputError(path.string(), "", "OpenCV's VideoWriter found no codec for " + ext +
                                                     " here (Debian's OpenCV writes .avi itself; .mp4 and .mkv need FFmpeg): "
                                                     "write an image sequence (--frames N -o DIR/) or try .avi"));
  impl_->bgr.create(height, width, CV_8UC3);
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::write(const ImageData& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw Failure(runtimeError("VideoWriter: a " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + " frame for a " +
                               std::to_string(width_) + "x" + std::to_string(height_) + " video"));
  for (int y = 0; y < height_; ++y) {
    uint8_t* row = impl_->bgr.ptr<uint8_t>(y);
    for (int x = 0; x < width_; ++x) {
      const float* p = frame.pixel(x, y); // premultiplied: over black as it is
      row[3 * x] = linearToSrgb8(p[2]), row[3 * x + 1] = linearToSrgb8(p[1]), row[3 * x + 2] = linearToSrgb8(p[0]);
    }
  }
  impl_->writer.write(impl_->bgr);
  ++frames_;
}

void VideoWriter::finish() {
  impl_->writer.release();
  impl_->temporary.commit();
}

} // namespace btfx::image
