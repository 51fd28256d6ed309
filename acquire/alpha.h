#pragma once
// Alpha at the object's contour (paper section 5.2). Per view (silhouette): the boundary band (pixels within
// bandPx of the contour) is divided into small patches by a Delaunay triangulation (cv::Subdiv2D) of points
// sampled along the band's inner and outer edges. Per image: for a patch, the nearest foreground and
// background regions (pixels well inside and well outside the silhouette, found greedily by growing a
// window about the patch) are clustered in RGB by k-means (cv::kmeans): the background region in the
// camera's background image (the capture set's, the same pixels with nothing on the platform; once per
// view, shared by all lamps), the foreground region in each image; every foreground cluster is linked
// to every background cluster, a pixel value is projected onto its nearest link, and alpha is the ratio
// |pixel - background| / |foreground - background| along it.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace btfx::acquire {

struct AlphaOptions {
  bool enabled = true;
  int bandPx = 2;          // the mixed band: within 2 pixels of the contour (antialiasing, mask error)
  int patchSpacingPx = 8;  // Delaunay points every 8 pixels along the band edges: patches of ~8 px
  int clusters = 3;        // k-means clusters per region
  int regionPixels = 96;   // the greedy search stops once a region has this many pixels
  int maxSearchPx = 64;    // and gives up beyond this half-width (no alpha for that patch)
};

// The per-view part: band, patch labels, each patch's background clusters.
class BoundaryMatte {
public:
  // background: the camera's background image (linear, CV_32FC3, the silhouette's size).
  BoundaryMatte(const cv::Mat1b& silhouette, const cv::Mat& background, const AlphaOptions& options);
  bool inBand(float u, float v) const;
  // Patch of the pixel nearest (u, v), or -1.
  int patchAt(float u, float v) const;
  size_t patchCount() const { return centres_.size(); }
  const cv::Point2f& centre(int patch) const { return centres_[size_t(patch)]; }
  const cv::Mat1b& foregroundCore() const { return fgCore_; }
  const cv::Mat1b& backgroundCore() const { return bgCore_; }
  const AlphaOptions& options() const { return options_; }
  // Background clusters of a patch (empty when no background region was found near it).
  const std::vector<cv::Vec3f>& backgroundClusters(int patch) const { return background_[size_t(patch)]; }

private:
  AlphaOptions options_;
  cv::Mat1b band_, fgCore_, bgCore_;
  cv::Mat1i labels_; // patch index + 1, 0 outside every patch
  std::vector<cv::Point2f> centres_;
  std::vector<std::vector<cv::Vec3f>> background_;
};

// Colour clusters of one patch's foreground and background regions in one image (linear BGR).
struct PatchClusters {
  bool valid = false;
  std::vector<cv::Vec3f> foreground, background;
};

PatchClusters clusterPatch(const BoundaryMatte& matte, const cv::Mat& image, int patch);

// Alpha of colour c against the nearest foreground-background link; 1 when the clusters are not valid.
float alphaFromClusters(const PatchClusters& clusters, const cv::Vec3f& c);

// The per-image part: clusters computed on first use of each patch (one image, one thread).
class ImageMatte {
public:
  ImageMatte(const BoundaryMatte& matte, const cv::Mat& image) : matte_(&matte), image_(&image) {}
  float alpha(float u, float v, const cv::Vec3f& colour);

private:
  const BoundaryMatte* matte_;
  const cv::Mat* image_;
  std::vector<int> done_; // per patch: 0 not computed, 1 computed
  std::vector<PatchClusters> clusters_;
};

} // namespace btfx::acquire
