#pragma once
// What the camera does to the light: 8-bit sRGB encoding with clipping (highlights saturate as on a real
// sensor) and additive Gaussian read noise in code values, reproducible from a seed and an image key
// without any shared random state, so that threads can encode images in any order.
#include <cstdint>

#include <opencv2/core.hpp>

namespace btfx::capture {

// Encodes linear RGB (3 floats per pixel, row-major) to a CV_8UC3 image in OpenCV's B, G, R order.
// noiseSigma is in 8-bit code values (0 for none); seed and key select the noise (same seed, key and
// input give the same bytes).
cv::Mat encodeSrgb8(const float* linear, int width, int height, float noiseSigma, uint64_t seed, uint64_t key);

// A well-mixed 64-bit hash (SplitMix64 finaliser).
uint64_t mixHash(uint64_t x);

// A standard normal deviate from a hash (for noise that must not depend on call order).
double normalFromHash(uint64_t h);

} // namespace btfx::capture
