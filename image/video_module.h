#pragma once
// The video module's C interface (image/video_module.cpp, the btfx_video shared module): OpenCV's
// VideoWriter behind plain types, so the btfx command loads videoio and the hundred libraries it brings
// (FFmpeg, GStreamer; 0.07 s at every start) only when it writes a video (video_writer.cpp).
#include <cstdint>

extern "C" {

struct BtfxVideoApi {
  // A writer for `path` (fourcc as OpenCV packs it, c1 | c2 << 8 | c3 << 16 | c4 << 24), or null when no
  // codec for it is present.
  void* (*open)(const char* path, int fourcc, double fps, int width, int height);
  // One frame of width x height BGR bytes, rows top to bottom.
  void (*write)(void* writer, const uint8_t* bgr);
  // Closes the file and frees the writer.
  void (*close)(void* writer);
};

// The one symbol the module exports.
const BtfxVideoApi* btfx_video_api();
}
