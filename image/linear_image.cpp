#include "image/linear_image.h"

#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "image/image_header.h"
#include "image/srgb.h"

namespace btfx::image {
namespace {

const std::vector<float>& decodeTable(int depth) {
  static const std::vector<float> t8(srgb8ToLinearTable().begin(), srgb8ToLinearTable().end());
  static const std::vector<float> t16 = [] {
    std::vector<float> t(65536);
    for (int i = 0; i < 65536; ++i) t[size_t(i)] = float(srgbToLinear(i / 65535.0));
    return t;
  }();
  return depth == CV_8U ? t8 : t16;
}

// Colour channels by table, alpha (channel 3 of 4) as linear coverage.
template <typename T>
cv::Mat decode(const cv::Mat& raw, const std::vector<float>& lut, double alphaScale) {
  const int channels = raw.channels();
  cv::Mat out(raw.size(), CV_MAKETYPE(CV_32F, channels));
  for (int y = 0; y < raw.rows; ++y) {
    const T* in = raw.ptr<T>(y);
    float* o = out.ptr<float>(y);
    for (int i = 0; i < channels * raw.cols; ++i)
      o[i] = channels == 4 && i % 4 == 3 ? float(double(in[i]) * alphaScale) : lut[size_t(in[i])];
  }
  return out;
}

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

Result<cv::Mat> read(const std::filesystem::path& path, Channels channels, int width, int height) {
  const std::string file = path.string();
  if (!std::filesystem::is_regular_file(path)) return inputError(file, {}, "no such image file");
  // The header's size first, so that a hostile header never asks the decoder for a huge allocation.
  const Result<ImageHeader> header = readImageHeader(path);
  if (!header) return header.error();
  if (header.value().width > kMaxImageSide || header.value().height > kMaxImageSide)
    return inputError(file, "size", "image size out of range");
  // No codec packs more than about a thousand raw bytes into one (deflate's limit is 1032:1; every pixel
  // is a byte at least): a header claiming more pixels than its file can hold is refused before the
  // decoder allocates them (the fuzzer found 16-byte files asking OpenCV for hundreds of megabytes).
  std::error_code ec;
  const uint64_t fileBytes = std::filesystem::file_size(path, ec);
  const uint64_t pixels = uint64_t(header.value().width) * uint64_t(header.value().height);
  if (!ec && pixels > 4096 * fileBytes + (1u << 16))
    return inputError(file, "size", "the header claims " + sizeText(header.value().width, header.value().height) +
                                        " pixels, more than a file of " + std::to_string(fileBytes) +
                                        " bytes can hold (truncated?)");
  cv::Mat raw;
  try {
    raw = cv::imread(file, channels == Channels::Bgra ? cv::IMREAD_UNCHANGED : cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  } catch (const cv::Exception& e) {
    return inputError(file, {}, std::string("cannot decode the image: ") + e.what());
  }
  if (raw.empty()) return inputError(file, {}, "cannot decode the image");
  if (raw.cols > kMaxImageSide || raw.rows > kMaxImageSide) return inputError(file, "size", "image size out of range");
  if (width > 0 && (raw.cols != width || raw.rows != height))
    return inputError(file, {}, "image is " + sizeText(raw.cols, raw.rows) + ", expected " + sizeText(width, height));
  const int want = channels == Channels::Bgra ? 4 : 3;
  if (raw.channels() != 1 && raw.channels() != 3 && raw.channels() != 4)
    return inputError(file, "channels", "expected 1, 3 or 4 channels");
  if (raw.channels() != want) {
    std::vector<cv::Mat> ch;
    cv::split(raw, ch);
    if (ch.size() == 1) ch = {ch[0], ch[0], ch[0]};
    if (want == 3) ch.resize(3);
    if (want == 4 && ch.size() == 3) {
      const double one = raw.depth() == CV_8U ? 255.0 : raw.depth() == CV_16U ? 65535.0 : 1.0;
      ch.push_back(cv::Mat(raw.size(), raw.depth(), cv::Scalar(one)));
    }
    cv::merge(ch, raw);
  }
  if (raw.depth() == CV_32F) return raw; // OpenEXR: linear already
  if (raw.depth() == CV_8U) return decode<uint8_t>(raw, decodeTable(CV_8U), 1.0 / 255.0);
  if (raw.depth() == CV_16U) return decode<uint16_t>(raw, decodeTable(CV_16U), 1.0 / 65535.0);
  return inputError(file, "bit depth", "expected 8 or 16 bits a channel");
}

} // namespace

Result<cv::Mat> readLinear(const std::filesystem::path& path, Channels channels) { return read(path, channels, 0, 0); }

Result<cv::Mat> readLinear(const std::filesystem::path& path, int width, int height) {
  return read(path, Channels::Bgr, width, height);
}

} // namespace btfx::image
