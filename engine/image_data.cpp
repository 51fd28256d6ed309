#include "engine/image_data.h"

#include <algorithm>
#include <cmath>

#include <Imath/ImathBox.h>
#include <OpenEXR/ImfArray.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "compress/base/atomic_file.h"
#include "compress/base/error.h"

namespace btfx::engine {
namespace {

// Bound on image sizes read from files: 16k x 16k is far beyond any capture or render btfx makes, and
// keeps a hostile header from asking for an unbounded allocation.
constexpr int kMaxImageSide = 16384;

std::string lowerExtension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

} // namespace

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
float linearToSrgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
uint8_t linearToSrgb8(float c) { return uint8_t(std::lround(linearToSrgb(c) * 255.0f)); }

void writeImage(const std::filesystem::path& path, const ImageData& image) {
  const std::string ext = lowerExtension(path);
  if (ext == ".png") {
    cv::Mat mat(image.height, image.width, CV_8UC4);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const float* p = image.pixel(x, y);
        // OpenCV stores BGRA; alpha is linear coverage, not sRGB-encoded.
        mat.at<cv::Vec4b>(y, x) = {linearToSrgb8(p[2]), linearToSrgb8(p[1]), linearToSrgb8(p[0]),
                                   uint8_t(std::lround(std::clamp(p[3], 0.0f, 1.0f) * 255.0f))};
      }
    writeViaTemporary(path, [&](const std::filesystem::path& temp) {
      if (!cv::imwrite(temp.string(), mat)) throw Failure(Error{ErrorKind::Runtime, path.string(), {}, "cannot write PNG"});
    });
  } else if (ext == ".exr") {
    writeViaTemporary(path, [&](const std::filesystem::path& temp) {
      std::vector<Imf::Rgba> pixels(size_t(image.width) * size_t(image.height));
      for (size_t i = 0; i < pixels.size(); ++i)
        pixels[i] = Imf::Rgba(image.rgba[i * 4], image.rgba[i * 4 + 1], image.rgba[i * 4 + 2], image.rgba[i * 4 + 3]);
      try {
        Imf::RgbaOutputFile file(temp.c_str(), image.width, image.height, Imf::WRITE_RGBA);
        file.setFrameBuffer(pixels.data(), 1, size_t(image.width));
        file.writePixels(image.height);
      } catch (const std::exception& e) {
        throw Failure(Error{ErrorKind::Runtime, path.string(), {}, std::string("cannot write EXR: ") + e.what()});
      }
    });
  } else {
    throw Failure(inputError(path.string(), "extension", "expected .png or .exr"));
  }
}

ImageData readImage(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  if (!std::filesystem::is_regular_file(path)) throw Failure(inputError(path.string(), {}, "no such image file"));
  if (ext == ".exr") {
    try {
      Imf::RgbaInputFile file(path.c_str());
      const Imath::Box2i dw = file.dataWindow();
      const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
      if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide)
        throw Failure(inputError(path.string(), "dataWindow", "image size out of range"));
      std::vector<Imf::Rgba> pixels(size_t(w) * size_t(h));
      file.setFrameBuffer(pixels.data() - dw.min.x - ptrdiff_t(dw.min.y) * w, 1, size_t(w));
      file.readPixels(dw.min.y, dw.max.y);
      ImageData out(w, h);
      for (size_t i = 0; i < pixels.size(); ++i) {
        out.rgba[i * 4] = pixels[i].r, out.rgba[i * 4 + 1] = pixels[i].g;
        out.rgba[i * 4 + 2] = pixels[i].b, out.rgba[i * 4 + 3] = pixels[i].a;
      }
      return out;
    } catch (const Failure&) {
      throw;
    } catch (const std::exception& e) {
      throw Failure(inputError(path.string(), {}, std::string("not a readable EXR file: ") + e.what()));
    }
  }
  if (ext != ".png") throw Failure(inputError(path.string(), "extension", "expected .png or .exr"));
  cv::Mat mat;
  try {
    mat = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    mat.release();
  }
  if (mat.empty()) throw Failure(inputError(path.string(), {}, "not a readable PNG file"));
  if (mat.cols > kMaxImageSide || mat.rows > kMaxImageSide)
    throw Failure(inputError(path.string(), "size", "image size out of range"));
  const double scale = mat.depth() == CV_16U ? 1.0 / 65535.0 : mat.depth() == CV_8U ? 1.0 / 255.0 : 0.0;
  if (scale == 0.0) throw Failure(inputError(path.string(), "bit depth", "expected 8 or 16 bits a channel"));
  cv::Mat f;
  mat.convertTo(f, CV_32F, scale);
  cv::Mat rgba;
  switch (f.channels()) {
  case 1: cv::cvtColor(f, rgba, cv::COLOR_GRAY2RGBA); break;
  case 3: cv::cvtColor(f, rgba, cv::COLOR_BGR2RGBA); break;
  case 4: cv::cvtColor(f, rgba, cv::COLOR_BGRA2RGBA); break;
  default: throw Failure(inputError(path.string(), "channels", "expected 1, 3 or 4 channels"));
  }
  ImageData out(rgba.cols, rgba.rows);
  for (int y = 0; y < rgba.rows; ++y)
    for (int x = 0; x < rgba.cols; ++x) {
      const cv::Vec4f p = rgba.at<cv::Vec4f>(y, x);
      float* o = out.pixel(x, y);
      o[0] = srgbToLinear(p[0]), o[1] = srgbToLinear(p[1]), o[2] = srgbToLinear(p[2]), o[3] = p[3];
    }
  return out;
}

} // namespace btfx::engine
