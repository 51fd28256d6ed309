#pragma once
// Procedural patterns for the built-in materials: deterministic value noise and printed text.
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "capture/geometry/vec3.h"

namespace btfx::capture {

// Smooth 3D value noise in [0, 1], deterministic (integer hashing, no global state).
float valueNoise(Vec3 p);
// Sum of octaves of valueNoise, in [0, 1].
float fractalNoise(Vec3 p, int octaves);

// A CV_32F mask in [0, 1] with text printed in white on black, fitted into width x height pixels with
// a margin (OpenCV's Hershey font, antialiased). Row 0 is the top of the text.
cv::Mat textMask(const std::string& text, int width, int height, int thickness);

// Bilinear lookup of a CV_32F mask at u, v in [0, 1] (u along columns, v down the rows); 0 outside.
float sampleMask(const cv::Mat& mask, float u, float v);

// sRGB-encoded colour (0..1 per channel) to linear.
Vec3 srgbToLinear(Vec3 srgb);

} // namespace btfx::capture
