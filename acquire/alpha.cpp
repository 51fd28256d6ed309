#include "acquire/alpha.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core/types_c.h>
#include <opencv2/imgproc.hpp>

namespace btfx::acquire {
namespace {

// Points every `spacing` pixels along the contours of mask.
void contourPoints(const cv::Mat1b& mask, int spacing, std::vector<cv::Point2f>& out) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  for (const auto& c : contours)
    for (size_t i = 0; i < c.size(); i += size_t(spacing)) out.emplace_back(float(c[i].x), float(c[i].y));
}


// The region's pixels nearest to centre, by a window grown until it holds `want` pixels of mask.
std::vector<cv::Vec3f> nearestRegion(const cv::Mat1b& mask, const cv::Mat& image, cv::Point2f centre,
                                     const AlphaOptions& o) {
  std::vector<cv::Vec3f> out;
  const int cx = int(std::lround(centre.x)), cy = int(std::lround(centre.y));
  for (int half = o.patchSpacingPx; half <= o.maxSearchPx; half *= 2) {
    out.clear();
    const int x0 = std::max(0, cx - half), x1 = std::min(mask.cols - 1, cx + half);
    const int y0 = std::max(0, cy - half), y1 = std::min(mask.rows - 1, cy + half);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (mask(y, x)) out.push_back(image.at<cv::Vec3f>(y, x));
    if (int(out.size()) >= o.regionPixels) return out;
  }
  return out.size() >= size_t(o.clusters) ? out : std::vector<cv::Vec3f>{};
}

std::vector<cv::Vec3f> kmeansCentres(const std::vector<cv::Vec3f>& colours, int k, uint64_t seed) {
  cv::Mat data(int(colours.size()), 3, CV_32F, const_cast<cv::Vec3f*>(colours.data()));
  cv::Mat labels, centres;
  // cv::kmeans draws its initial centres from the thread's RNG: seeding it makes the result
  // independent of which thread clusters which patch.
  cv::theRNG() = cv::RNG(seed);
  cv::kmeans(data, k, labels, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 10, 1e-4), 1,
             cv::KMEANS_PP_CENTERS, centres);
  std::vector<cv::Vec3f> out;
  for (int i = 0; i < centres.rows; ++i) out.emplace_back(centres.at<float>(i, 0), centres.at<float>(i, 1), centres.at<float>(i, 2));
  return out;
}

} // namespace

BoundaryMatte::BoundaryMatte(const cv::Mat1b& silhouette, const cv::Mat& background, const AlphaOptions& options)
    : options_(options) {
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * options.bandPx + 1, 2 * options.bandPx + 1));
  cv::Mat1b inner, outer;
  cv::erode(silhouette, inner, kernel);
  cv::dilate(silhouette, outer, kernel);
  band_ = outer - inner;
  // Regions for the colour clusters: a further band away from the contour, so that no mixed pixel enters.
  const cv::Mat wide = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(4 * options.bandPx + 3, 4 * options.bandPx + 3));
  cv::erode(silhouette, fgCore_, wide);
  cv::Mat1b notSilhouette = 255 - silhouette;
  cv::erode(notSilhouette, bgCore_, wide);
  labels_ = cv::Mat1i::zeros(silhouette.size());

  std::vector<cv::Point2f> points;
  contourPoints(inner, options.patchSpacingPx, points);
  contourPoints(outer, options.patchSpacingPx, points);
  if (points.size() < 3) return;
  cv::Subdiv2D subdiv(cv::Rect(-2, -2, silhouette.cols + 4, silhouette.rows + 4));
  subdiv.insert(points);
  std::vector<cv::Vec6f> triangles;
  subdiv.getTriangleList(triangles);
  // Only small triangles are patches of the band; the long ones span the silhouette's inside or outside.
  const float maxEdge = 3.0f * float(options.patchSpacingPx + 2 * options.bandPx);
  for (const cv::Vec6f& t : triangles) {
    const cv::Point2f a(t[0], t[1]), b(t[2], t[3]), c(t[4], t[5]);
    if (cv::norm(a - b) > maxEdge || cv::norm(b - c) > maxEdge || cv::norm(c - a) > maxEdge) continue;
    const cv::Point poly[3] = {cv::Point(cvRound(a.x), cvRound(a.y)), cv::Point(cvRound(b.x), cvRound(b.y)),
                               cv::Point(cvRound(c.x), cvRound(c.y))};
    centres_.push_back((a + b + c) / 3.0f);
    cv::fillConvexPoly(labels_, poly, 3, cv::Scalar(int(centres_.size())));
  }
  background_.resize(centres_.size());
  for (size_t i = 0; i < centres_.size(); ++i) {
    const std::vector<cv::Vec3f> bg = nearestRegion(bgCore_, background, centres_[i], options_);
    if (!bg.empty()) background_[i] = kmeansCentres(bg, options_.clusters, 0x632be59bd9b4e019ull + uint64_t(i));
  }
}

bool BoundaryMatte::inBand(float u, float v) const {
  const int x = std::clamp(int(std::lround(u)), 0, band_.cols - 1), y = std::clamp(int(std::lround(v)), 0, band_.rows - 1);
  return band_(y, x) != 0;
}

int BoundaryMatte::patchAt(float u, float v) const {
  const int x0 = std::clamp(int(std::lround(u)), 0, labels_.cols - 1), y0 = std::clamp(int(std::lround(v)), 0, labels_.rows - 1);
  // A band pixel between two filtered triangles takes the nearest labelled pixel within a patch's size.
  for (int r = 0; r <= options_.patchSpacingPx; ++r)
    for (int y = std::max(0, y0 - r); y <= std::min(labels_.rows - 1, y0 + r); ++y)
      for (int x = std::max(0, x0 - r); x <= std::min(labels_.cols - 1, x0 + r); ++x) {
        if (std::max(std::abs(x - x0), std::abs(y - y0)) != r) continue;
        if (labels_(y, x) > 0) return labels_(y, x) - 1;
      }
  return -1;
}


PatchClusters clusterPatch(const BoundaryMatte& matte, const cv::Mat& image, int patch) {
  PatchClusters out;
  const AlphaOptions& o = matte.options();
  const cv::Point2f c = matte.centre(patch);
  if (matte.backgroundClusters(patch).empty()) return out;
  const std::vector<cv::Vec3f> fg = nearestRegion(matte.foregroundCore(), image, c, o);
  if (fg.empty()) return out;
  out.foreground = kmeansCentres(fg, o.clusters, 0x9e3779b97f4a7c15ull + uint64_t(patch));
  out.background = matte.backgroundClusters(patch);
  out.valid = true;
  return out;
}

float alphaFromClusters(const PatchClusters& clusters, const cv::Vec3f& c) {
  if (!clusters.valid) return 1;
  double best = std::numeric_limits<double>::infinity(), alpha = 1;
  for (const cv::Vec3f& f : clusters.foreground)
    for (const cv::Vec3f& b : clusters.background) {
      const cv::Vec3d fb = cv::Vec3d(f) - cv::Vec3d(b), cb = cv::Vec3d(c) - cv::Vec3d(b);
      const double len2 = fb.dot(fb);
      const double t = len2 > 1e-12 ? std::clamp(cb.dot(fb) / len2, 0.0, 1.0) : 1.0;
      const cv::Vec3d off = cb - fb * t;
      const double d = off.dot(off);
      if (d < best) {
        best = d;
        alpha = t;
      }
    }
  return float(alpha);
}

float ImageMatte::alpha(float u, float v, const cv::Vec3f& colour) {
  const int patch = matte_->patchAt(u, v);
  if (patch < 0) return 1;
  if (done_.empty()) {
    done_.assign(matte_->patchCount(), 0);
    clusters_.resize(matte_->patchCount());
  }
  if (!done_[size_t(patch)]) {
    clusters_[size_t(patch)] = clusterPatch(*matte_, *image_, patch);
    done_[size_t(patch)] = 1;
  }
  return alphaFromClusters(clusters_[size_t(patch)], colour);
}

} // namespace btfx::acquire
