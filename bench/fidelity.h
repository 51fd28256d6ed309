#pragma once
// `btfx bench fidelity`: how close the engine's renders of a compressed model (or of the raw database)
// come to the ground truth of a synthetic capture (capture/FORMAT.md "Ground truth"), at captured
// conditions and off the lattice. Each truth view is rendered with its true camera and light over a
// transparent background, composited over the true backdrop with the render's alpha, and compared with
// the noise-free truth image over the true object mask (coverage >= 1/2): PSNR and SSIM of 8-bit sRGB
// codes, per frame and per group.
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/render/btf_view.h"
#include "format/model_format.h"
#include "engine/vk/device.h"

namespace btfx::engine {
class TextureSource;
}

namespace btfx::bench {

// Groups of truth views, by their kind in truth.json: captured (lattice), the view only off the lattice
// (view_off), the light only (light_off), both (both_off and the random novel views); and held back: a
// lattice view whose slot the drawn data lacks (`btfx bench report` leaves such slots out of acquisition,
// so the render there interpolates its neighbours, as off the lattice, at a condition a photograph shows).
enum class FidelityGroup { Captured, ViewOff, LightOff, BothOff, HeldBack };
inline constexpr int kFidelityGroups = 5;
const char* fidelityGroupName(FidelityGroup g);

struct FidelityFrame {
  std::string name; // the truth view's name (views/NAME.png)
  FidelityGroup group = FidelityGroup::Captured;
  double psnr = 0, ssim = 0;
  size_t maskPixels = 0;   // pixels the object covers at least half
  double coveredShare = 0; // of those, the share the render covers at least half (alpha >= 1/2)
};

struct FidelityGroupSummary {
  size_t frames = 0;
  double meanPsnr = 0, meanSsim = 0, worstPsnr = 0;
  std::string worstFrame;
};

struct FidelityReport {
  std::string drawn; // the model or database
  std::vector<FidelityFrame> frames;
  FidelityGroupSummary groups[kFidelityGroups];
  FidelityGroupSummary offLattice; // the three off-lattice groups together (not the held-back views)
};

struct FidelityOptions {
  engine::RenderPath path = engine::RenderPath::Decode;
  bool alpha = true;
  // Where to write each group's worst frame beside its truth and a difference image (empty: nowhere).
  std::filesystem::path worstDir;
};

// One truth view, loaded once (its images checked against its scene's size): the condition to render,
// the noise-free image (8-bit BGR), the object mask (8-bit) and the backdrop (linear BGR, float).
struct TruthView {
  std::string name; // views/NAME.png
  FidelityGroup group = FidelityGroup::Captured;
  engine::BtfView view;
  cv::Mat truth, mask, backdrop;
  std::optional<std::array<int, 4>> slot; // a lattice view's capture slot [a, b, g, d]
};

// The views of truthDir (a DIR-truth folder) in truth.json's order; lattice views named in heldBack are in
// the HeldBack group. Input errors name the file and field.
std::vector<TruthView> loadTruthViews(const std::filesystem::path& truthDir, const std::set<std::string>& heldBack = {});

// A view rendered by `source` over a transparent background and composited over the view's backdrop with
// the render's alpha (8-bit sRGB BGR), where it covers, and the share of the mask's pixels it covers at least half.
struct TruthRender {
  cv::Mat composed;
  cv::Mat coverage; // 8-bit: 255 where the render's alpha is at least 1/2
  double coveredShare = 0;
};
TruthRender renderTruthView(const engine::Device& device, engine::TextureSource& source, const TruthView& view,
                            const FidelityOptions& options);

// Each render against its view's truth image, or against `against[i]` (8-bit BGR, one per view: the raw
// database's renders, say) where that is given, over the view's mask; per frame and per group. With
// worstDir set, each group's worst frame is written there beside what it was compared with and a difference.
FidelityReport compareRenders(const std::vector<TruthView>& views, const std::vector<TruthRender>& renders,
                              const std::string& drawn, const std::vector<cv::Mat>* against = nullptr,
                              const std::filesystem::path& worstDir = {});

// What draws `drawn`: a raw database (.btfdb; the decode path only) or a compressed model (anything else),
// read into `model`, which must outlive the source.
std::unique_ptr<engine::TextureSource> openDrawn(const engine::Device& device, const std::filesystem::path& drawn,
                                                 engine::RenderPath path, std::optional<format::Model>& model);

// Renders every view of truthDir (a DIR-truth folder) with `drawn`, a compressed model (.btfm) or a raw
// database (.btfdb). Input errors name the file and field; the views' images must match their scenes'
// sizes. onFrame (may be empty) is called after each frame.
FidelityReport runFidelity(const engine::Device& device, const std::filesystem::path& truthDir,
                           const std::filesystem::path& drawn, const FidelityOptions& options,
                           const std::function<void()>& onFrame = {});

// The number of views of a truth folder (for a progress bar).
size_t fidelityFrameCount(const std::filesystem::path& truthDir);

// PSNR (dB, of 8-bit codes, every channel) and mean SSIM (Gaussian window, sigma 1.5, per channel then
// averaged) of a against b, both CV_8UC3, over the pixels where mask (CV_8UC1) is >= 128. Identical
// images give PSNR infinity and SSIM 1. Exposed for tests.
struct ImageFidelity {
  double psnr = 0, ssim = 0;
  size_t pixels = 0;
};
ImageFidelity compareMasked(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask);

// The report as a table (one line per group and for all off-lattice frames) and as CSV (one row a frame).
std::string formatFidelity(const FidelityReport& report);
// What `drawn` loses against `reference` (the same truth rendered with, say, the raw database the model
// was compressed from), group by group: the reference's mean PSNR minus drawn's (dB; compression's cost
// where the reference is the database), as a table.
double fidelityCost(const FidelityGroupSummary& drawn, const FidelityGroupSummary& reference);
std::string formatFidelityCost(const FidelityReport& drawn, const FidelityReport& reference);
std::string formatFidelityCsv(const FidelityReport& report);

} // namespace btfx::bench
