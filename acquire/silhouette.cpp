#include "acquire/silhouette.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "base/parallel.h"
#include "base/progress.h"
#include "image/srgb.h"

namespace btfx::acquire {
namespace {

// Read noise is additive in the camera's encoded values, not in linear light: differences are taken
// after sRGB encoding so that one noise level holds for dark backdrop and bright object alike.
class SrgbEncoder {
public:
  SrgbEncoder() {
    for (int i = 0; i <= kSteps; ++i) lut_[size_t(i)] = exact(float(i) / kSteps);
  }
  void apply(cv::Mat& image) const { // CV_32FC3 (or any CV_32F), in place
    const int rows = image.rows, cols = image.cols * image.channels();
    for (int y = 0; y < rows; ++y) {
      float* p = image.ptr<float>(y);
      for (int x = 0; x < cols; ++x) p[x] = encode(p[x]);
    }
  }

private:
  static constexpr int kSteps = 4096; // linear interpolation of the curve: error far below one code value
  static float exact(float v) { return image::srgbEncode(v); }
  float encode(float v) const {
    if (!(v > 0)) return 0;
    if (v >= 1) return exact(v); // EXR highlights
    const float s = v * kSteps;
    const int i = std::min(int(s), kSteps - 1);
    const float t = s - float(i);
    return lut_[size_t(i)] + t * (lut_[size_t(i) + 1] - lut_[size_t(i)]);
  }
  std::array<float, kSteps + 1> lut_{};
};

// Below this the measured noise is quantisation, not read noise: one 8-bit code value is uniform noise
// of 1/sqrt(12) codes.
constexpr double kMinSigma = 0.3 / 255.0;

// Immerkaer's noise estimator made robust: the 3x3 kernel cancels smooth shading, its response to white
// noise of sigma has standard deviation 6 sigma, and the median ignores edges and texture. Pixels where
// exclude is non-zero are left out (the object, once a first mask is known).
double estimateNoise(const std::vector<cv::Mat>& diffs, const cv::Mat1b& exclude) {
  static const cv::Mat kernel = (cv::Mat_<float>(3, 3) << 1, -2, 1, -2, 4, -2, 1, -2, 1);
  std::vector<float> values;
  for (const cv::Mat& d : diffs) {
    cv::Mat response;
    cv::filter2D(d, response, CV_32F, kernel, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    const int channels = response.channels();
    // Every second row and column: plenty of samples for a median, a quarter of the sorting.
    for (int y = 1; y + 1 < response.rows; y += 2) {
      const float* r = response.ptr<float>(y);
      const uint8_t* e = exclude.empty() ? nullptr : exclude.ptr<uint8_t>(y);
      for (int x = 1; x + 1 < response.cols; x += 2) {
        if (e && e[x]) continue;
        for (int c = 0; c < channels; ++c) values.push_back(std::abs(r[x * channels + c]));
      }
    }
  }
  if (values.size() < 1000) return -1; // too little background to measure on
  auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return std::max(kMinSigma, double(*mid) / (0.6745 * 6.0));
}

// The threshold on a pixel's largest chi-square(3) statistic over `images` independent images such that
// the probability that noise alone passes it is q.
double maxStatisticThreshold(double q, int images) {
  const double perImage = -std::expm1(std::log1p(-q) / double(std::max(1, images)));
  return chiSquare3Quantile(perImage);
}

cv::Mat1b thresholdMask(const cv::Mat1f& z2, double strong, double weak, int minRegion) {
  const cv::Mat1b hi = z2 > strong, lo = z2 > weak;
  cv::Mat1i labels;
  cv::Mat stats, centroids;
  const int n = cv::connectedComponentsWithStats(lo, labels, stats, centroids, 8, CV_32S);
  std::vector<uint8_t> keep(size_t(std::max(n, 1)), 0);
  for (int y = 0; y < hi.rows; ++y)
    for (int x = 0; x < hi.cols; ++x)
      if (hi(y, x)) keep[size_t(labels(y, x))] = 1;
  keep[0] = 0; // label 0 is the background of lo
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) < minRegion) keep[size_t(i)] = 0;
  cv::Mat1b mask(z2.size(), uint8_t(0));
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (keep[size_t(labels(y, x))]) mask(y, x) = 255;

  // Fill pin holes (background regions not reaching the image border and smaller than minRegion): a
  // false hole would carve a tunnel through the hull, a false fill of a pin-sized true hole costs little.
  const cv::Mat1b background = mask == 0;
  const int m = cv::connectedComponentsWithStats(background, labels, stats, centroids, 4, CV_32S);
  std::vector<uint8_t> fill(size_t(std::max(m, 1)), 0);
  for (int i = 1; i < m; ++i) {
    const int x0 = stats.at<int>(i, cv::CC_STAT_LEFT), y0 = stats.at<int>(i, cv::CC_STAT_TOP);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    const bool border = x0 == 0 || y0 == 0 || x0 + w == mask.cols || y0 + h == mask.rows;
    fill[size_t(i)] = !border && stats.at<int>(i, cv::CC_STAT_AREA) < minRegion;
  }
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (fill[size_t(labels(y, x))]) mask(y, x) = 255;
  return mask;
}

std::string viewName(int a, int b) {
  char s[32];
  std::snprintf(s, sizeof s, "a%02d_b%02d", a, b);
  return s;
}

struct ViewResult {
  cv::Mat1b mask;
  double sigma = 0;
  int images = 0;
  std::optional<Error> error;
};

ViewResult silhouetteOfView(const capture::CaptureSet& set, int a, int b, const cv::Mat& background,
                            const SrgbEncoder& encoder, const SilhouetteOptions& options, Progress& progress) {
  const capture::Rig& rig = set.rig;
  std::vector<capture::Slot> slots;
  for (int g = 0; g < rig.lampCircleCount; ++g)
    for (int d = 0; d < int(rig.lamps.size()); ++d)
      if (const capture::Slot s{a, b, g, d}; !rig.isMissing(s)) slots.push_back(s);
  ViewResult out;
  out.images = int(slots.size());
  if (slots.empty()) return out; // no evidence: an empty mask

  const int samples = std::clamp(options.noiseImages, 1, int(slots.size()));
  cv::Mat1f maxD2(rig.height, rig.width, 0.0f);
  std::vector<cv::Mat> sampled;
  int nextSample = 0;
  for (size_t k = 0; k < slots.size(); ++k) {
    Result<cv::Mat> image = capture::loadCaptureImage(set, slots[k]);
    progress.advance();
    if (!image) {
      out.error = image.error();
      return out;
    }
    cv::Mat diff = image.value();
    encoder.apply(diff);
    cv::subtract(diff, background, diff);
    cv::Mat squared, d2;
    cv::multiply(diff, diff, squared);
    cv::transform(squared, d2, cv::Matx13f(1, 1, 1));
    cv::max(maxD2, d2, maxD2);
    if (nextSample < samples && k == size_t(nextSample) * slots.size() / size_t(samples)) {
      sampled.push_back(diff);
      ++nextSample;
    }
  }

  const double pixels = double(rig.width) * rig.height;
  const double strong = maxStatisticThreshold(std::min(0.5, options.falseAlarmsPerView / pixels), out.images);
  const double weak = maxStatisticThreshold(std::clamp(options.weakFraction, 1e-12, 0.5), out.images);
  auto maskFor = [&](double sigma) {
    const cv::Mat1f z2 = maxD2 / float(sigma * sigma);
    return thresholdMask(z2, strong, std::min(weak, strong), options.minRegionPixels);
  };
  // First pass: noise measured over the whole image (the object's texture biases it up a little); the
  // second measures it on the background only, away from the first mask's anti-aliased edges.
  double sigma = estimateNoise(sampled, cv::Mat1b());
  if (sigma < 0) sigma = kMinSigma;
  cv::Mat1b mask = maskFor(sigma);
  cv::Mat1b near;
  cv::dilate(mask, near, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
  if (const double refined = estimateNoise(sampled, near); refined > 0 && std::abs(refined - sigma) > 1e-3 * sigma) {
    sigma = refined;
    mask = maskFor(sigma);
  }
  out.sigma = sigma;
  out.mask = mask;
  if (cv::countNonZero(mask) == 0)
    out.error = inputError(set.dir.string(), "images/" + viewName(a, b) + "_*",
                           "no object found against the background image in any of the view's " +
                               std::to_string(out.images) + " images (empty silhouette)");
  return out;
}

} // namespace

double chiSquare3Tail(double x) {
  if (x <= 0) return 1;
  return std::erfc(std::sqrt(x / 2)) + std::sqrt(2 * x / M_PI) * std::exp(-x / 2);
}

double chiSquare3Quantile(double p) {
  double lo = 0, hi = 1;
  while (chiSquare3Tail(hi) > p && hi < 1e4) hi *= 2;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chiSquare3Tail(mid) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Result<Silhouettes> computeSilhouettes(const capture::CaptureSet& set, const SilhouetteOptions& options,
                                       SilhouetteReport* report) {
  const auto start = std::chrono::steady_clock::now();
  const capture::Rig& rig = set.rig;
  const SrgbEncoder encoder;
  std::vector<cv::Mat> backgrounds;
  for (int b = 0; b < int(rig.cameras.size()); ++b) {
    Result<cv::Mat> background = capture::loadBackgroundImage(set, b);
    if (!background) return background.error();
    encoder.apply(background.value());
    backgrounds.push_back(std::move(background.value()));
  }

  Silhouettes out;
  out.turntableCount = rig.turntableCount;
  out.cameraCount = int(rig.cameras.size());
  const size_t views = size_t(out.turntableCount) * size_t(out.cameraCount);
  std::vector<ViewResult> results(views);
  size_t present = 0;
  for (size_t i = 0; i < set.images.size(); ++i) present += !set.images[i].empty();
  Progress progress("silhouettes", present);
  parallelFor(views, options.threads, [&](size_t i) {
    const int a = int(i) / out.cameraCount, b = int(i) % out.cameraCount;
    results[i] = silhouetteOfView(set, a, b, backgrounds[size_t(b)], encoder, options, progress);
  });

  size_t usable = 0;
  for (ViewResult& r : results) {
    if (r.error) return *r.error; // the first failing view in view order: deterministic
    usable += !r.mask.empty();
  }
  if (usable == 0) return inputError(set.dir.string(), "images", "no view has any image: nothing to find the object in");
  if (report) *report = SilhouetteReport{};
  for (ViewResult& r : results) {
    if (report) {
      report->noiseSigma.push_back(r.sigma);
      report->imagesUsed.push_back(r.images);
      report->objectFraction.push_back(r.mask.empty() ? 0.0 : double(cv::countNonZero(r.mask)) / double(r.mask.total()));
    }
    out.masks.push_back(std::move(r.mask));
  }
  if (report) report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

} // namespace btfx::acquire
