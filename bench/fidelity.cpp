#include "bench/fidelity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "base/atomic_file.h"
#include "base/json.h"
#include "engine/render/database_source.h"
#include "scene/scene_renderer.h"
#include "engine/render/texture_source.h"
#include "format/model_format.h"
#include "image/image_header.h"
#include "image/linear_image.h"
#include "image/srgb.h"

namespace btfx::bench {
namespace fs = std::filesystem;
namespace {

std::optional<FidelityGroup> groupOfKind(const std::string& kind) {
  if (kind == "lattice") return FidelityGroup::Captured;
  if (kind == "view_off") return FidelityGroup::ViewOff;
  if (kind == "light_off") return FidelityGroup::LightOff;
  if (kind == "both_off" || kind == "novel") return FidelityGroup::BothOff;
  return std::nullopt;
}

// An 8-bit image of our own truth folder, its header checked before decoding (image/image_header.h).
cv::Mat readTruthImage(const fs::path& path, int flags, int width, int height) {
  const image::ImageHeader header = image::readImageHeader(path).take();
  if (header.width != width || header.height != height)
    throw Failure(inputError(path.string(), "size", std::to_string(header.width) + "x" + std::to_string(header.height) +
                                                        ", the view's scene says " + std::to_string(width) + "x" +
                                                        std::to_string(height)));
  cv::Mat m;
  try {
    m = cv::imread(path.string(), flags);
  } catch (const cv::Exception& e) {
    throw Failure(inputError(path.string(), {}, std::string("cannot decode the image: ") + e.what()));
  }
  if (m.empty() || m.depth() != CV_8U) throw Failure(inputError(path.string(), {}, "not an 8-bit image"));
  return m;
}

// The render (linear RGBA, premultiplied by its blend over a transparent clear) over the backdrop (linear
// BGR), as 8-bit sRGB BGR.
cv::Mat composite(const image::ImageData& render, const cv::Mat& backdrop) {
  cv::Mat out(render.height, render.width, CV_8UC3);
  for (int y = 0; y < render.height; ++y)
    for (int x = 0; x < render.width; ++x) {
      const float* p = render.pixel(x, y);
      const cv::Vec3f bg = backdrop.at<cv::Vec3f>(y, x);
      const float keep = 1.0f - std::clamp(p[3], 0.0f, 1.0f);
      out.at<cv::Vec3b>(y, x) = {image::linearToSrgb8(p[2] + keep * bg[0]), image::linearToSrgb8(p[1] + keep * bg[1]),
                                 image::linearToSrgb8(p[0] + keep * bg[2])};
    }
  return out;
}

void writePng(const fs::path& path, const cv::Mat& image) {
  writeViaTemporary(path, [&](const fs::path& temp) {
    if (!cv::imwrite(temp.string(), image)) throw Failure(Error{ErrorKind::Runtime, path.string(), {}, "cannot write PNG"});
  });
}

struct Worst {
  double psnr = std::numeric_limits<double>::infinity();
  std::string name;
  cv::Mat render, truth;
};

} // namespace

const char* fidelityGroupName(FidelityGroup g) {
  switch (g) {
  case FidelityGroup::Captured: return "captured";
  case FidelityGroup::ViewOff: return "view off";
  case FidelityGroup::LightOff: return "light off";
  case FidelityGroup::BothOff: return "both off";
  case FidelityGroup::HeldBack: return "held back";
  }
  return "?";
}

ImageFidelity compareMasked(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  CV_Assert(a.type() == CV_8UC3 && b.type() == CV_8UC3 && mask.type() == CV_8UC1 && a.size() == b.size() &&
            a.size() == mask.size());
  cv::Mat x, y;
  a.convertTo(x, CV_64FC3);
  b.convertTo(y, CV_64FC3);
  const cv::Size window(11, 11);
  const double sigma = 1.5, c1 = std::pow(0.01 * 255, 2), c2 = std::pow(0.03 * 255, 2);
  cv::Mat mx, my, mxx, myy, mxy;
  cv::GaussianBlur(x, mx, window, sigma);
  cv::GaussianBlur(y, my, window, sigma);
  cv::GaussianBlur(x.mul(x), mxx, window, sigma);
  cv::GaussianBlur(y.mul(y), myy, window, sigma);
  cv::GaussianBlur(x.mul(y), mxy, window, sigma);
  ImageFidelity f;
  double squared = 0, ssim = 0;
  for (int r = 0; r < a.rows; ++r)
    for (int c = 0; c < a.cols; ++c) {
      if (mask.at<uint8_t>(r, c) < 128) continue;
      ++f.pixels;
      for (int k = 0; k < 3; ++k) {
        const double d = x.at<cv::Vec3d>(r, c)[k] - y.at<cv::Vec3d>(r, c)[k];
        squared += d * d;
        const double ux = mx.at<cv::Vec3d>(r, c)[k], uy = my.at<cv::Vec3d>(r, c)[k];
        const double vx = mxx.at<cv::Vec3d>(r, c)[k] - ux * ux, vy = myy.at<cv::Vec3d>(r, c)[k] - uy * uy;
        const double cxy = mxy.at<cv::Vec3d>(r, c)[k] - ux * uy;
        ssim += ((2 * ux * uy + c1) * (2 * cxy + c2)) / ((ux * ux + uy * uy + c1) * (vx + vy + c2));
      }
    }
  if (f.pixels == 0) return f;
  const double mse = squared / double(3 * f.pixels);
  f.psnr = mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
  f.ssim = ssim / double(3 * f.pixels);
  return f;
}

size_t fidelityFrameCount(const fs::path& truthDir) {
  const fs::path indexPath = truthDir / "truth.json";
  const nlohmann::json index = readJsonFile(indexPath);
  return JsonField(index, indexPath.string())["views"].size();
}

std::vector<TruthView> loadTruthViews(const fs::path& truthDir, const std::set<std::string>& heldBack) {
  const fs::path indexPath = truthDir / "truth.json";
  const nlohmann::json index = readJsonFile(indexPath);
  const JsonField root(index, indexPath.string());
  if (root["format"].string() != "btfx-truth") root["format"].fail("expected \"btfx-truth\" (a DIR-truth folder of btfx synth)");
  const JsonField views = root["views"];
  std::vector<TruthView> out;
  for (size_t i = 0; i < views.size(); ++i) {
    const JsonField v = views[i];
    const std::optional<FidelityGroup> group = groupOfKind(v["kind"].string());
    if (!group) v["kind"].fail("unknown kind (lattice, novel, view_off, light_off, both_off)");
    if (!v.has("mask") || !v.has("background"))
      v.fail("no mask or background: a truth folder from an older btfx synth; run btfx synth again");
    TruthView t;
    t.name = fs::path(v["image"].string()).stem().string();
    t.group = *group == FidelityGroup::Captured && heldBack.count(t.name) ? FidelityGroup::HeldBack : *group;
    if (*group == FidelityGroup::Captured && v.has("slot")) {
      const JsonField s = v["slot"];
      if (s.size() != 4) s.fail("expected [a, b, g, d]");
      t.slot = std::array<int, 4>{};
      for (size_t k = 0; k < 4; ++k) (*t.slot)[k] = int(s[k].integer(0, 1 << 16));
    }
    t.view = scene::firstObjectView(scene::readScene(truthDir / v["scene"].string()), 0.0);
    const int w = t.view.camera.width, h = t.view.camera.height;
    t.truth = readTruthImage(truthDir / v["image"].string(), cv::IMREAD_COLOR, w, h);
    t.mask = readTruthImage(truthDir / v["mask"].string(), cv::IMREAD_GRAYSCALE, w, h);
    t.backdrop = image::readLinear(truthDir / v["background"].string(), w, h).take();
    out.push_back(std::move(t));
  }
  for (const std::string& name : heldBack)
    if (std::none_of(out.begin(), out.end(), [&](const TruthView& t) { return t.name == name && t.group == FidelityGroup::HeldBack; }))
      throw Failure(inputError(indexPath.string(), "views", "no lattice view " + name + " to hold back"));
  return out;
}

TruthRender renderTruthView(const engine::Device& device, engine::TextureSource& source, const TruthView& t,
                            const FidelityOptions& options) {
  engine::BtfView view = t.view;
  view.path = options.path;
  view.alpha = options.alpha;
  view.background = {0, 0, 0, 0};
  const image::ImageData render = engine::renderView(device, source, view);
  TruthRender out;
  out.composed = composite(render, t.backdrop);
  out.coverage = cv::Mat(render.height, render.width, CV_8UC1, cv::Scalar(0));
  size_t covered = 0, masked = 0;
  for (int y = 0; y < render.height; ++y)
    for (int x = 0; x < render.width; ++x) {
      const bool covers = render.pixel(x, y)[3] >= 0.5f;
      if (covers) out.coverage.at<uint8_t>(y, x) = 255;
      if (t.mask.at<uint8_t>(y, x) >= 128) {
        ++masked;
        if (covers) ++covered;
      }
    }
  out.coveredShare = masked ? double(covered) / double(masked) : 0.0;
  return out;
}

FidelityReport compareRenders(const std::vector<TruthView>& views, const std::vector<TruthRender>& renders,
                              const std::string& drawn, const std::vector<cv::Mat>* against, const fs::path& worstDir) {
  if (renders.size() != views.size() || (against && against->size() != views.size()))
    throw Failure(runtimeError("compareRenders: " + std::to_string(renders.size()) + " renders for " + std::to_string(views.size()) + " views"));
  FidelityReport report;
  report.drawn = drawn;
  Worst worst[kFidelityGroups];
  for (size_t i = 0; i < views.size(); ++i) {
    const TruthView& t = views[i];
    const cv::Mat& reference = against ? (*against)[i] : t.truth;
    const ImageFidelity f = compareMasked(renders[i].composed, reference, t.mask);
    FidelityFrame frame;
    frame.name = t.name;
    frame.group = t.group;
    frame.psnr = f.psnr;
    frame.ssim = f.ssim;
    frame.maskPixels = f.pixels;
    frame.coveredShare = renders[i].coveredShare;
    report.frames.push_back(frame);
    Worst& wst = worst[int(t.group)];
    if (!worstDir.empty() && (wst.name.empty() || f.psnr < wst.psnr)) {
      wst.psnr = f.psnr;
      wst.name = frame.name;
      wst.render = renders[i].composed;
      wst.truth = reference;
    }
  }

  auto summarise = [&](auto&& pick) {
    FidelityGroupSummary s;
    s.worstPsnr = std::numeric_limits<double>::infinity();
    for (const FidelityFrame& f : report.frames) {
      if (!pick(f)) continue;
      ++s.frames;
      s.meanPsnr += f.psnr;
      s.meanSsim += f.ssim;
      if (f.psnr < s.worstPsnr) s.worstPsnr = f.psnr, s.worstFrame = f.name;
    }
    if (s.frames) s.meanPsnr /= double(s.frames), s.meanSsim /= double(s.frames);
    else s.worstPsnr = 0;
    return s;
  };
  for (int g = 0; g < kFidelityGroups; ++g)
    report.groups[g] = summarise([g](const FidelityFrame& f) { return int(f.group) == g; });
  report.offLattice = summarise([](const FidelityFrame& f) {
    return f.group == FidelityGroup::ViewOff || f.group == FidelityGroup::LightOff || f.group == FidelityGroup::BothOff;
  });

  if (!worstDir.empty()) {
    fs::create_directories(worstDir);
    const char* compared = against ? ".reference.png" : ".truth.png";
    for (const Worst& wst : worst) {
      if (wst.name.empty()) continue;
      cv::Mat diff;
      cv::absdiff(wst.render, wst.truth, diff);
      diff.convertTo(diff, CV_8UC3, 4.0); // differences x 4, saturated
      writePng(worstDir / (wst.name + ".render.png"), wst.render);
      writePng(worstDir / (wst.name + compared), wst.truth);
      writePng(worstDir / (wst.name + ".diff.png"), diff);
    }
  }
  return report;
}

std::unique_ptr<engine::TextureSource> openDrawn(const engine::Device& device, const fs::path& drawn, engine::RenderPath path,
                                                 std::optional<format::Model>& model) {
  if (drawn.extension() == ".btfdb") {
    if (path == engine::RenderPath::Factored)
      throw Failure(inputError(drawn.string(), "", "a raw database has no factors: the factored path needs a compressed model"));
    return std::make_unique<engine::DatabaseTextureSource>(drawn);
  }
  model = format::readModel(drawn).take();
  return std::make_unique<engine::ModelTextureSource>(device, *model);
}

FidelityReport runFidelity(const engine::Device& device, const fs::path& truthDir, const fs::path& drawn,
                           const FidelityOptions& options, const std::function<void()>& onFrame) {
  const std::vector<TruthView> views = loadTruthViews(truthDir);
  std::optional<format::Model> model;
  const std::unique_ptr<engine::TextureSource> source = openDrawn(device, drawn, options.path, model);
  std::vector<TruthRender> renders;
  for (const TruthView& t : views) {
    renders.push_back(renderTruthView(device, *source, t, options));
    if (onFrame) onFrame();
  }
  return compareRenders(views, renders, drawn.string(), nullptr, options.worstDir);
}

std::string formatFidelity(const FidelityReport& r) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-12s %7s %10s %8s %10s  %s\n", "group", "frames", "PSNR (dB)", "SSIM", "worst (dB)",
                "worst frame");
  out += line;
  auto row = [&](const char* name, const FidelityGroupSummary& s) {
    if (s.frames == 0) return;
    std::snprintf(line, sizeof line, "%-12s %7zu %10.2f %8.4f %10.2f  %s\n", name, s.frames, s.meanPsnr, s.meanSsim,
                  s.worstPsnr, s.worstFrame.c_str());
    out += line;
  };
  for (int g = 0; g < kFidelityGroups; ++g) row(fidelityGroupName(FidelityGroup(g)), r.groups[g]);
  row("off lattice", r.offLattice);
  return out;
}

double fidelityCost(const FidelityGroupSummary& drawn, const FidelityGroupSummary& reference) {
  return reference.meanPsnr - drawn.meanPsnr;
}

std::string formatFidelityCost(const FidelityReport& drawn, const FidelityReport& reference) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-12s %7s %12s %12s %10s\n", "group", "frames", "drawn (dB)", "reference", "cost (dB)");
  out += line;
  auto row = [&](const char* name, const FidelityGroupSummary& d, const FidelityGroupSummary& r) {
    if (d.frames == 0) return;
    std::snprintf(line, sizeof line, "%-12s %7zu %12.2f %12.2f %10.2f\n", name, d.frames, d.meanPsnr, r.meanPsnr,
                  fidelityCost(d, r));
    out += line;
  };
  for (int g = 0; g < kFidelityGroups; ++g) row(fidelityGroupName(FidelityGroup(g)), drawn.groups[g], reference.groups[g]);
  row("off lattice", drawn.offLattice, reference.offLattice);
  return out;
}

std::string formatFidelityCsv(const FidelityReport& r) {
  std::string out = "frame,group,psnr_db,ssim,mask_pixels,covered_share\n";
  char line[256];
  for (const FidelityFrame& f : r.frames) {
    std::snprintf(line, sizeof line, "%s,%s,%.4f,%.6f,%zu,%.6f\n", f.name.c_str(), fidelityGroupName(f.group), f.psnr,
                  f.ssim, f.maskPixels, f.coveredShare);
    out += line;
  }
  return out;
}

} // namespace btfx::bench
