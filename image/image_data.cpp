#include "image/image_data.h"

#include <algorithm>
#include <cstddef>
#include <cmath>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "base/atomic_file.h"
#include "base/error.h"
#include "image/linear_image.h"

namespace btfx::image {

void writeImage(const std::filesystem::path& path, const ImageData& image) {
  const std::string ext = lowerExtension(path);
  if (ext == ".png") {
    cv::Mat mat(image.height, image.width, CV_8UC4);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const float* p = image.pixel(x, y);
        // PNG's alpha is straight (unassociated, the PNG specification): the colour is divided by the
        // coverage the frame holds it multiplied by. OpenCV stores BGRA; alpha is linear, not sRGB-encoded.
        const float a = std::clamp(p[3], 0.0f, 1.0f);
        const float unassociate = a > 0.0f && a < 1.0f ? 1.0f / a : 1.0f;
        mat.at<cv::Vec4b>(y, x) = {linearToSrgb8(p[2] * unassociate), linearToSrgb8(p[1] * unassociate),
                                   linearToSrgb8(p[0] * unassociate), uint8_t(std::lround(a * 255.0f))};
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
        if (image.depth.empty()) {
          Imf::RgbaOutputFile file(temp.c_str(), image.width, image.height, Imf::WRITE_RGBA);
          file.setFrameBuffer(pixels.data(), 1, size_t(image.width));
          file.writePixels(image.height);
        } else { // RGBA as above plus Z, the depth, in 32-bit float as compositors expect
          if (image.depth.size() != pixels.size()) throw std::runtime_error("the depth has not one value a pixel");
          Imf::Header header(image.width, image.height);
          for (const char* c : {"R", "G", "B", "A"}) header.channels().insert(c, Imf::Channel(Imf::HALF));
          header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
          Imf::FrameBuffer frame;
          const size_t stride = sizeof(Imf::Rgba) * size_t(image.width);
          char* base = reinterpret_cast<char*>(pixels.data());
          frame.insert("R", Imf::Slice(Imf::HALF, base + offsetof(Imf::Rgba, r), sizeof(Imf::Rgba), stride));
          frame.insert("G", Imf::Slice(Imf::HALF, base + offsetof(Imf::Rgba, g), sizeof(Imf::Rgba), stride));
          frame.insert("B", Imf::Slice(Imf::HALF, base + offsetof(Imf::Rgba, b), sizeof(Imf::Rgba), stride));
          frame.insert("A", Imf::Slice(Imf::HALF, base + offsetof(Imf::Rgba, a), sizeof(Imf::Rgba), stride));
          frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(image.depth.data())), sizeof(float),
                                       sizeof(float) * size_t(image.width)));
          Imf::OutputFile file(temp.c_str(), header);
          file.setFrameBuffer(frame);
          file.writePixels(image.height);
        }
      } catch (const std::exception& e) {
        throw Failure(Error{ErrorKind::Runtime, path.string(), {}, std::string("cannot write EXR: ") + e.what()});
      }
    });
  } else {
    throw Failure(inputError(path.string(), "extension", "expected .png or .exr"));
  }
}

std::string lowerExtension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

ImageData resizeImage(const ImageData& image, int width, int height) {
  if (image.width == width && image.height == height) return image;
  ImageData out(width, height);
  const cv::Mat in(image.height, image.width, CV_32FC4, const_cast<float*>(image.rgba.data()));
  cv::Mat dst(height, width, CV_32FC4, out.rgba.data());
  const bool shrink = width < image.width && height < image.height;
  cv::resize(in, dst, cv::Size(width, height), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

ImageData readImage(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  if (!std::filesystem::is_regular_file(path)) throw Failure(inputError(path.string(), {}, "no such image file"));
  if (ext != ".png" && ext != ".exr") throw Failure(inputError(path.string(), "extension", "expected .png or .exr"));
  const cv::Mat bgra = readLinear(path, Channels::Bgra).take();
  ImageData out(bgra.cols, bgra.rows);
  const bool straight = ext == ".png"; // PNG's straight alpha back to the premultiplied colour of ImageData
  for (int y = 0; y < bgra.rows; ++y)
    for (int x = 0; x < bgra.cols; ++x) {
      const cv::Vec4f p = bgra.at<cv::Vec4f>(y, x);
      float* o = out.pixel(x, y);
      const float associate = straight && p[3] < 1.0f ? std::max(p[3], 0.0f) : 1.0f;
      o[0] = p[2] * associate, o[1] = p[1] * associate, o[2] = p[0] * associate, o[3] = p[3];
    }
  return out;
}

} // namespace btfx::image
