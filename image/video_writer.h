#pragma once
// A video of rendered frames through OpenCV's VideoWriter (FFmpeg's codecs where Debian's OpenCV has
// them): .mp4 (MPEG-4 part 2), .avi (Motion JPEG, which OpenCV writes itself), .mkv (MPEG-4). Frames
// are linear premultiplied RGBA (image_data.h), encoded to 8-bit sRGB over black: a video has no alpha.
// Written under a temporary name and renamed into place by finish(), so a run that stops early leaves
// nothing half-written.
#include <filesystem>
#include <memory>

#include "image/image_data.h"

namespace btfx {
class Temporary;
}

namespace btfx::image {

class VideoWriter {
public:
  // Failure(Input) naming the file where its extension is not one of the above or no codec for it is
  // present ("OpenCV's VideoWriter found no codec for .mp4 here: write an image sequence instead").
  VideoWriter(const std::filesystem::path& path, double fps, int width, int height);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const ImageData& frame); // the frame must have the video's size (Failure(Runtime) if not)
  void finish();                      // closes the file and renames it into place
  int frames() const { return frames_; }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_, frames_ = 0;
};

} // namespace btfx::image
