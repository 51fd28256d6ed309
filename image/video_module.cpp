// The btfx_video module: OpenCV's VideoWriter behind image/video_module.h's C interface.
#include "image/video_module.h"

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace {

struct Writer {
  cv::VideoWriter writer;
  int width = 0, height = 0;
};

void* openWriter(const char* path, int fourcc, double fps, int width, int height) {
  auto* w = new Writer{cv::VideoWriter(), width, height};
  w->writer.open(path, fourcc, fps, cv::Size(width, height), true);
  if (!w->writer.isOpened()) {
    delete w;
    return nullptr;
  }
  return w;
}

void writeFrame(void* writer, const uint8_t* bgr) {
  auto* w = static_cast<Writer*>(writer);
  const cv::Mat frame(w->height, w->width, CV_8UC3, const_cast<uint8_t*>(bgr));
  w->writer.write(frame);
}

void closeWriter(void* writer) {
  auto* w = static_cast<Writer*>(writer);
  w->writer.release();
  delete w;
}

const BtfxVideoApi kApi{openWriter, writeFrame, closeWriter};

} // namespace

extern "C" __attribute__((visibility("default"))) const BtfxVideoApi* btfx_video_api() { return &kApi; }
