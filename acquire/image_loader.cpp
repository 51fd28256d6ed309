#include "acquire/image_loader.h"

#include <cmath>
#include <vector>

#include <opencv2/imgcodecs.hpp>

namespace btfx::acquire {
namespace {

float srgbToLinear(double v) { return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4)); }

const std::vector<float>& table(int bits) {
  static const std::vector<float> t8 = [] {
    std::vector<float> t(256);
    for (int i = 0; i < 256; ++i) t[size_t(i)] = srgbToLinear(i / 255.0);
    return t;
  }();
  static const std::vector<float> t16 = [] {
    std::vector<float> t(65536);
    for (int i = 0; i < 65536; ++i) t[size_t(i)] = srgbToLinear(i / 65535.0);
    return t;
  }();
  return bits == 8 ? t8 : t16;
}

template <typename T>
cv::Mat decode(const cv::Mat& raw, const std::vector<float>& lut) {
  cv::Mat out(raw.size(), CV_32FC3);
  for (int y = 0; y < raw.rows; ++y) {
    const T* in = raw.ptr<T>(y);
    float* o = out.ptr<float>(y);
    for (int i = 0; i < 3 * raw.cols; ++i) o[i] = lut[size_t(in[i])];
  }
  return out;
}

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

} // namespace

Result<cv::Mat> loadImageLinear(const capture::CaptureSet& set, const capture::Slot& slot) {
  const std::string path = set.image(slot).string();
  cv::Mat raw;
  try {
    raw = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  } catch (const cv::Exception& e) {
    return inputError(path, {}, std::string("cannot decode the image: ") + e.what());
  }
  if (raw.empty()) return inputError(path, {}, "cannot decode the image");
  if (raw.cols != set.rig.width || raw.rows != set.rig.height)
    return inputError(path, {}, "image is " + sizeText(raw.cols, raw.rows) + ", expected " +
                                    sizeText(set.rig.width, set.rig.height));
  if (raw.channels() == 1) cv::merge(std::vector<cv::Mat>{raw, raw, raw}, raw);
  if (raw.channels() == 4) {
    std::vector<cv::Mat> ch;
    cv::split(raw, ch);
    ch.resize(3);
    cv::merge(ch, raw);
  }
  if (raw.channels() != 3) return inputError(path, {}, "expected 1, 3 or 4 channels");
  if (raw.depth() == CV_32F) return raw; // OpenEXR: linear already
  if (raw.depth() == CV_8U) return decode<uint8_t>(raw, table(8));
  if (raw.depth() == CV_16U) return decode<uint16_t>(raw, table(16));
  return inputError(path, {}, "unsupported pixel type");
}

} // namespace btfx::acquire
