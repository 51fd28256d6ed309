#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "image/image_data.h"
#include "image/video_writer.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

using namespace btfx;
namespace fs = std::filesystem;

namespace {

fs::path outDir() {
  fs::path d = fs::path(BTFX_TEST_OUTPUT_DIR) / "image_data";
  fs::create_directories(d);
  return d;
}

image::ImageData pattern() {
  image::ImageData img(17, 9);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      float* p = img.pixel(x, y);
      p[0] = float(x) / 16.0f, p[1] = float(y) / 8.0f, p[2] = float((x + y) % 3) / 2.0f, p[3] = 1.0f;
    }
  return img;
}

} // namespace

TEST_CASE("images round-trip through PNG (8-bit sRGB) and EXR (linear half)") {
  const image::ImageData img = pattern();
  for (const char* name : {"pattern.png", "pattern.exr"}) {
    CAPTURE(name);
    const fs::path path = outDir() / name;
    image::writeImage(path, img);
    const image::ImageData back = image::readImage(path);
    REQUIRE(back.width == img.width);
    REQUIRE(back.height == img.height);
    double worst = 0;
    for (size_t i = 0; i < img.rgba.size(); ++i) worst = std::max(worst, double(std::abs(back.rgba[i] - img.rgba[i])));
    CHECK(worst < 0.01); // half floats: 1e-3; 8-bit sRGB: under half a code
  }
}

TEST_CASE("PNG holds straight alpha (the colour divided by coverage), EXR premultiplied; both read back premultiplied") {
  image::ImageData img(2, 1);
  // A half-covered pixel of linear 0.5 grey blended over a transparent frame: premultiplied 0.25, alpha 0.5.
  for (int c = 0; c < 3; ++c) img.pixel(0, 0)[c] = 0.25f;
  img.pixel(0, 0)[3] = 0.5f;
  img.pixel(1, 0)[3] = 0.0f; // nothing drawn
  const fs::path png = outDir() / "half.png", exr = outDir() / "half.exr";
  image::writeImage(png, img);
  image::writeImage(exr, img);
  // The file's own bytes: sRGB of the straight colour 0.5 is code 188; alpha 128.
  const cv::Mat raw = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  REQUIRE(raw.type() == CV_8UC4);
  CHECK(int(raw.at<cv::Vec4b>(0, 0)[0]) == int(image::linearToSrgb8(0.5f)));
  CHECK(int(raw.at<cv::Vec4b>(0, 0)[3]) == 128);
  for (const fs::path& p : {png, exr}) {
    CAPTURE(p);
    const image::ImageData back = image::readImage(p);
    CHECK(back.pixel(0, 0)[0] == doctest::Approx(0.25).epsilon(0.02));
    CHECK(back.pixel(0, 0)[3] == doctest::Approx(0.5).epsilon(0.01));
    CHECK(back.pixel(1, 0)[0] == 0.0f);
  }
}

TEST_CASE("bad image files are input errors that name the file") {
  const fs::path dir = outDir();
  SUBCASE("missing") {
    CHECK_THROWS_WITH_AS(image::readImage(dir / "absent.png"), doctest::Contains("absent.png"), Failure);
  }
  SUBCASE("truncated PNG and EXR") {
    image::writeImage(dir / "whole.png", pattern());
    image::writeImage(dir / "whole.exr", pattern());
    for (const char* ext : {".png", ".exr"}) {
      std::ifstream in(dir / (std::string("whole") + ext), std::ios::binary);
      std::string bytes((std::istreambuf_iterator<char>(in)), {});
      const fs::path cut = dir / (std::string("cut") + ext);
      std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 3);
      try {
        image::readImage(cut);
        FAIL("a truncated file was read");
      } catch (const Failure& f) {
        CHECK(f.error().kind == ErrorKind::Input);
        CHECK(f.error().file == cut.string());
      }
    }
  }
  SUBCASE("an EXR attribute after dataWindow declaring more bytes than the file (OpenEXR would allocate them)") {
    image::writeImage(dir / "whole.exr", pattern());
    std::ifstream in(dir / "whole.exr", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const std::string window = std::string("dataWindow") + '\0' + "box2i" + '\0';
    const size_t after = bytes.find(window) + window.size() + 4 + 16;
    REQUIRE(after < bytes.size());
    const std::string evil = std::string("zz") + '\0' + "opaque" + '\0' + std::string("\xf0\xff\xff\x7f", 4) + "abcd";
    const fs::path bad = dir / "huge_attribute.exr";
    std::ofstream(bad, std::ios::binary) << bytes.substr(0, after) + evil + bytes.substr(after);
    try {
      image::readImage(bad);
      FAIL("an attribute larger than its file was handed to OpenEXR");
    } catch (const Failure& f) {
      CHECK(f.error().field == "EXR header");
      CHECK(f.error().message.find("attribute zz") != std::string::npos);
    }
  }
  SUBCASE("an unknown extension") {
    CHECK_THROWS_WITH_AS(image::writeImage(dir / "x.bmp", pattern()), doctest::Contains("expected .png or .exr"), Failure);
  }
}

TEST_CASE("EXR with depth: a Z channel in 32-bit float beside the colour, which reads back as before") {
  image::ImageData img = pattern();
  img.depth.resize(size_t(img.width) * size_t(img.height));
  for (size_t i = 0; i < img.depth.size(); ++i) img.depth[i] = i == 3 ? INFINITY : 1.5f + 0.001f * float(i);
  const fs::path path = outDir() / "depth.exr";
  image::writeImage(path, img);
  Imf::InputFile file(path.c_str());
  REQUIRE(file.header().channels().findChannel("Z") != nullptr);
  CHECK(file.header().channels().findChannel("Z")->type == Imf::FLOAT);
  std::vector<float> z(img.depth.size());
  Imf::FrameBuffer frame;
  frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(z.data()), sizeof(float), sizeof(float) * size_t(img.width)));
  file.setFrameBuffer(frame);
  file.readPixels(0, img.height - 1);
  CHECK(z == img.depth); // exact: float in, float out
  const image::ImageData back = image::readImage(path);
  REQUIRE(back.rgba.size() == img.rgba.size());
  for (size_t i = 0; i < img.rgba.size(); ++i) CHECK(back.rgba[i] == doctest::Approx(img.rgba[i]).epsilon(2e-3)); // half floats
  img.depth.pop_back();
  CHECK_THROWS_AS(image::writeImage(outDir() / "bad_depth.exr", img), Failure);
  CHECK(!fs::exists(outDir() / "bad_depth.exr"));
}

TEST_CASE("videos: frames through OpenCV's VideoWriter, written under a temporary name until finished") {
  const fs::path dir = outDir() / "video";
  fs::remove_all(dir);
  fs::create_directories(dir);
  image::ImageData img(16, 8); // video codecs want even sizes
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = float(i % 7) / 6.0f;
  CHECK_THROWS_AS(image::VideoWriter(dir / "odd.avi", 24.0, 17, 9), Failure);
  {
    image::VideoWriter video(dir / "clip.avi", 24.0, img.width, img.height);
    for (int i = 0; i < 3; ++i) video.write(img);
    CHECK(!fs::exists(dir / "clip.avi")); // not yet in place
    CHECK_THROWS_AS(video.write(image::ImageData(4, 4)), Failure);
    video.finish();
    CHECK(video.frames() == 3);
  }
  std::ifstream in(dir / "clip.avi", std::ios::binary);
  char head[12] = {};
  in.read(head, 12);
  CHECK(std::string(head, 4) == "RIFF");
  CHECK(std::string(head + 8, 4) == "AVI ");
  cv::VideoCapture capture((dir / "clip.avi").string());
  REQUIRE(capture.isOpened());
  int frames = 0;
  for (cv::Mat m; capture.read(m);) {
    ++frames;
    CHECK(m.cols == img.width);
  }
  CHECK(frames == 3);
  { image::VideoWriter unfinished(dir / "left.avi", 24.0, img.width, img.height); unfinished.write(img); }
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  CHECK(files == 1); // an unfinished video leaves nothing behind
  try {
    image::VideoWriter wrong(dir / "clip.gif", 24.0, img.width, img.height);
    FAIL("a .gif video was accepted");
  } catch (const Failure& f) {
    CHECK(f.error().kind == ErrorKind::Input);
    CHECK(f.error().file == (dir / "clip.gif").string());
  }
}
