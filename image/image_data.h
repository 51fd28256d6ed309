#pragma once
// Images on the CPU: linear RGBA float pixels, row-major, top row first. PNG files hold 8-bit (or 16-bit)
// sRGB; EXR files hold linear half/float. Readers are safe on hostile files (sizes checked, codec errors
// caught) and report Input errors naming the file; writers go through a temporary and a rename.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "image/srgb.h"

namespace btfx::image {

struct ImageData {
  int width = 0, height = 0;
  std::vector<float> rgba; // linear, 4 floats a pixel; colour premultiplied by alpha (as blending leaves it)
  // Optional, one a pixel: camera-space depth (along the optical axis, world units), +infinity where
  // nothing is drawn. EXR writes it as the Z channel (32-bit float), for compositing elsewhere.
  std::vector<float> depth;

  ImageData() = default;
  ImageData(int w, int h) : width(w), height(h), rgba(size_t(w) * size_t(h) * 4, 0.0f) {}
  float* pixel(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
  const float* pixel(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

// A file's extension in lower case (".exr" for "shot.EXR"): how writeImage and VideoWriter pick a format.
std::string lowerExtension(const std::filesystem::path& path);

// The image resampled to width x height (OpenCV's area filter when shrinking, bilinear when growing), on
// its premultiplied colour. Same size: a copy.
ImageData resizeImage(const ImageData& image, int width, int height);

// Writes by extension: .png (8-bit sRGB, with straight alpha as the PNG specification says: the colour
// divided by alpha) or .exr (linear half RGBA, premultiplied as OpenEXR's convention is). Other
// extensions are an Input error. Throws Failure.
void writeImage(const std::filesystem::path& path, const ImageData& image);
// Reads .png (8 or 16 bit, gray/RGB/RGBA; straight alpha, multiplied back in) or .exr. Throws
// Failure(Input) naming the file.
ImageData readImage(const std::filesystem::path& path);

} // namespace btfx::image
