#pragma once
// Silhouettes by background subtraction (paper section 3): one mask per view (turntable index a,
// camera b), shared by every lamp of that view, so that a region dark under one lamp (unlit, shadowed)
// is still found where another lamp lights it. Contract between the hull (carving) and texture stages.
#include <vector>

#include <opencv2/core.hpp>

#include "capture/format/capture_set.h"
#include "base/error.h"

namespace btfx::acquire {

struct Silhouettes {
  int turntableCount = 0, cameraCount = 0;
  // masks[a * cameraCount + b]: 255 object, 0 background; image size. A view none of whose slots has an
  // image (all listed missing) has an empty Mat: there is no evidence there, carving skips it.
  std::vector<cv::Mat1b> masks;
  const cv::Mat1b& at(int a, int b) const { return masks[size_t(a * cameraCount + b)]; }
};

struct SilhouetteOptions {
  // Expected count of pure-noise pixels per view that pass the strong threshold before clean-up. The
  // threshold follows from it and the camera noise measured in the images (never a fixed grey level).
  double falseAlarmsPerView = 0.5;
  // Fraction of pure-noise pixels that pass the weak (hysteresis) threshold; such pixels only join the
  // silhouette when connected to strong ones, which keeps thin, faint parts without speckle.
  double weakFraction = 0.01;
  // Connected object regions smaller than this are dropped, background holes smaller than this filled
  // (pixels). Small so that thin parts stay; the statistics already make speckle rare.
  int minRegionPixels = 3;
  // Images whose noise is measured, per view (evenly spread over its lamps).
  int noiseImages = 6;
  int threads = 0; // 0: one per core; the masks do not depend on it
};

// What the silhouette stage measured, per view in masks order.
struct SilhouetteReport {
  std::vector<double> noiseSigma;  // camera noise of image minus background, sRGB-encoded units (1 = white)
  std::vector<int> imagesUsed;     // present images of the view
  std::vector<double> objectFraction; // fraction of the view's pixels in the silhouette
  double seconds = 0;
};

// Background subtraction over every present image of the set: per view, each pixel's largest colour
// difference to the camera's background image over all lamps of the view, in units of the noise measured
// on that view's image-minus-background differences (median of a Laplacian filter, refined on the
// background once a first mask is known); a two-level (hysteresis) threshold derived from a false-alarm
// rate; small regions and holes cleaned. Views run in parallel; the result does not depend on threads.
// An unreadable image is its input Error; a view whose mask comes out empty is an input Error naming the
// view (the object must be seen in every view that has images).
Result<Silhouettes> computeSilhouettes(const capture::CaptureSet& set, const SilhouetteOptions& options,
                                       SilhouetteReport* report = nullptr);

// Upper tail of the chi-square distribution with 3 degrees of freedom, P(X > x).
double chiSquare3Tail(double x);
// The x with chiSquare3Tail(x) = p, for p in (0, 1).
double chiSquare3Quantile(double p);

} // namespace btfx::acquire
