// Silhouettes from a capture of a known object (a matte ball with a one-pixel rod on top, photographed
// with read noise against a backdrop exactly as dark as the ball's unlit side): the masks match the
// analytic silhouettes, the rod survives, the unlit side is found through the other lamps, the noise is
// measured, and unreadable or empty input gives errors naming the file or view.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include <opencv2/imgproc.hpp>

#include "acquire/silhouette.h"
#include "analytic_scene.h"
#include "capture/format/capture_writer.h"
#include "image/srgb.h"

using namespace btfx;
using namespace btfx::acquire;
using namespace btfx::acquire::test;
namespace fs = std::filesystem;

namespace {

constexpr int kSize = 128;
constexpr double kNoiseCodes = 2.0;
const Eigen::Vector3d kAlbedo(0.55, 0.45, 0.35);
constexpr double kFill = 0.05;
// The backdrop is the ball's unlit colour: an image shows no difference there, only other lamps do.
const Eigen::Vector3d kBackdrop = kFill * kAlbedo;

cv::Mat photograph(const cv::Mat3d& linear, std::mt19937_64& random) {
  std::normal_distribution<double> noise(0, kNoiseCodes);
  cv::Mat3b out(linear.size());
  for (int y = 0; y < linear.rows; ++y)
    for (int x = 0; x < linear.cols; ++x)
      for (int c = 0; c < 3; ++c)
        out(y, x)[c] = cv::saturate_cast<uint8_t>(255 * image::linearToSrgb(linear(y, x)[c]) + noise(random));
  return out;
}

fs::path writeCapture(const std::string& name, const capture::Rig& rig, const HitTest& object) {
  const fs::path dir = fs::path(BTFX_TEST_OUTPUT_DIR) / "acquire" / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  capture::CaptureWriter writer(dir, rig);
  std::mt19937_64 random(7);
  const cv::Mat3d backdrop(rig.height, rig.width, cv::Vec3d(kBackdrop.z(), kBackdrop.y(), kBackdrop.x())); // BGR
  for (int b = 0; b < int(rig.cameras.size()); ++b) writer.writeBackground(b, photograph(backdrop, random));
  for (const capture::Slot& s : rig.allSlots()) {
    if (rig.isMissing(s)) continue;
    const Eigen::Vector3d light = capture::lightDirectionObject(rig, s);
    cv::Mat3d image = backdrop.clone();
    for (int y = 0; y < rig.height; ++y)
      for (int x = 0; x < rig.width; ++x) {
        Eigen::Vector3d o, d, n;
        double t;
        pixelRay(rig, s.a, s.b, x, y, o, d);
        if (!object(o, d, t, n)) continue;
        const Eigen::Vector3d c = kAlbedo * (kFill + 0.8 * std::max(0.0, n.dot(light)));
        image(y, x) = cv::Vec3d(c.z(), c.y(), c.x());
      }
    writer.writeImage(s, photograph(image, random));
  }
  writer.commit();
  return dir;
}

} // namespace

TEST_CASE("silhouettes of a known ball with a thin rod") {
  const capture::Rig rig = capture::smallRig(kSize, kSize);
  const double radius = 0.6, rodRadius = 0.012, rodTop = 1.1; // the rod is 2 r f / z = 1.1 px wide
  const HitTest object = sphereWithRod(radius, rodRadius, rodTop);
  const fs::path dir = writeCapture("silhouette_ball", rig, object);
  const Result<capture::CaptureSet> set = capture::readCaptureSet(dir);
  REQUIRE(set.ok());

  SilhouetteReport report;
  const Result<Silhouettes> s = computeSilhouettes(set.value(), {}, &report);
  REQUIRE_MESSAGE(s.ok(), (s.ok() ? "" : s.error().describe()));
  REQUIRE(s.value().masks.size() == 8);
  const Silhouettes truth = analyticSilhouettes(rig, object);
  const Silhouettes ball = analyticSilhouettes(rig, sphere(radius));
  const Silhouettes rod = analyticSilhouettes(rig, sphereWithRod(0, rodRadius, rodTop));

  for (size_t v = 0; v < truth.masks.size(); ++v) {
    CAPTURE(v);
    const cv::Mat1b& got = s.value().masks[v];
    const cv::Mat1b& want = truth.masks[v];
    // Noise: image minus background has sqrt(2) x 2 codes (plus quantisation) of noise.
    const double expected = std::sqrt(2 * (kNoiseCodes * kNoiseCodes + 1.0 / 12)) / 255;
    CHECK(report.noiseSigma[v] > 0.85 * expected);
    CHECK(report.noiseSigma[v] < 1.15 * expected);
    CHECK(report.imagesUsed[v] == 11);

    // Every disagreement is a pixel the outline passes within one pixel of.
    cv::Mat1b outline, inner, outer;
    cv::dilate(want, outer, cv::Mat());
    cv::erode(want, inner, cv::Mat());
    outline = outer - inner;
    const cv::Mat1b wrong = (got != want) & (outline == 0);
    CHECK(cv::countNonZero(wrong) == 0);
    const int disagree = cv::countNonZero(got != want);
    CHECK(disagree < 0.03 * cv::countNonZero(want));

    // The rod (one pixel wide) is kept along its length.
    const cv::Mat1b rodOnly = rod.masks[v] & (ball.masks[v] == 0);
    const int rodPixels = cv::countNonZero(rodOnly);
    REQUIRE(rodPixels > 20);
    CHECK(cv::countNonZero(rodOnly & got) > 0.9 * rodPixels);
  }

  SUBCASE("the unlit side is found though no single image shows it") {
    // Under the top lamp (d = 2, elevation 90) the ball's lower half is exactly backdrop-coloured in
    // camera 0's images, yet it is in the mask.
    const cv::Mat1b& got = s.value().at(0, 0);
    const int centreRow = (kSize - 1) / 2;
    int lower = 0, found = 0;
    for (int y = centreRow + 3; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        if (ball.at(0, 0)(y, x)) {
          ++lower;
          found += got(y, x) != 0;
        }
    REQUIRE(lower > 500);
    CHECK(found == lower);
  }
}

TEST_CASE("silhouette errors name the file or the view") {
  const capture::Rig rig = capture::smallRig(32, 32);
  SUBCASE("an unreadable image") {
    const fs::path dir = writeCapture("silhouette_broken", rig, sphere(0.6));
    const capture::Slot slot{1, 1, 2, 0};
    REQUIRE_FALSE(rig.isMissing(slot));
    const fs::path image = dir / capture::slotFileName(slot);
    const Result<capture::CaptureSet> set = capture::readCaptureSet(dir);
    REQUIRE(set.ok());
    std::ofstream(image, std::ios::binary | std::ios::trunc) << "not a png";
    const Result<Silhouettes> s = computeSilhouettes(set.value(), {});
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().kind == ErrorKind::Input);
    CHECK(s.error().describe().find("a01_b01_g02_d00") != std::string::npos);
  }
  SUBCASE("a view without the object") {
    const fs::path dir = writeCapture("silhouette_empty", rig, [](const Eigen::Vector3d&, const Eigen::Vector3d&, double&, Eigen::Vector3d&) { return false; });
    const Result<capture::CaptureSet> set = capture::readCaptureSet(dir);
    REQUIRE(set.ok());
    const Result<Silhouettes> s = computeSilhouettes(set.value(), {});
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().kind == ErrorKind::Input);
    CHECK(s.error().describe().find("a00_b00") != std::string::npos);
    CHECK(s.error().describe().find("empty silhouette") != std::string::npos);
  }
}

TEST_CASE("chi-square tail and quantile agree") {
  for (double p : {0.5, 1e-2, 1e-5, 1e-9}) CHECK(chiSquare3Tail(chiSquare3Quantile(p)) == doctest::Approx(p).epsilon(1e-6));
  CHECK(chiSquare3Tail(7.815) == doctest::Approx(0.05).epsilon(1e-3)); // the textbook 95% point
}

TEST_CASE("silhouettes do not depend on the thread count") {
  const capture::Rig rig = capture::smallRig(48, 48);
  const fs::path dir = writeCapture("silhouette_threads", rig, sphereWithRod(0.6, 0.03, 1.1));
  const capture::CaptureSet set = capture::readCaptureSet(dir).take();
  SilhouetteOptions one, three;
  one.threads = 1;
  three.threads = 3;
  const Silhouettes a = computeSilhouettes(set, one).take(), b = computeSilhouettes(set, three).take();
  REQUIRE(a.masks.size() == b.masks.size());
  for (size_t v = 0; v < a.masks.size(); ++v) CHECK(cv::countNonZero(a.masks[v] != b.masks[v]) == 0);
}
