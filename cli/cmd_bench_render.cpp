// btfx bench render: milliseconds per frame of a compressed model, headless, for the decode and the
// factored path, a still and a moving camera, optionally with every tensor cut to K terms (the factored
// path's cost grows with K, the warm decode path's does not). A benchmark, not a test.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "base/atomic_file.h"
#include "format/model_format.h"
#include "engine/render/btf_view.h"
#include "cli/command.h"
#include "engine/vk/device.h"
#include "engine/vk/render_target.h"

namespace btfx::cli {
namespace {

glm::dvec3 direction(double azimuthDeg, double elevationDeg) {
  const double a = azimuthDeg * std::numbers::pi / 180, e = elevationDeg * std::numbers::pi / 180;
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

// The model with every channel tensor cut to its first `terms` terms (the greedy expansion's terms come
// in decreasing order, so this is the model a looser stopping rule would give).
format::Model truncated(const format::Model& model, size_t terms) {
  format::Model m = model;
  for (format::ModelChannel& t : m.tensors) {
    format::QuantizedExpansion& e = t.terms;
    const size_t keep = std::min(terms, e.terms());
    e.alpha.resize(keep);
    for (size_t mode = 0; mode < e.q.size(); ++mode) {
      e.q[mode].resize(keep * e.dims[mode]);
      e.scales[mode].resize(keep);
    }
  }
  return m;
}

double meanTerms(const format::Model& model) {
  double sum = 0;
  for (const format::ModelChannel& t : model.tensors) sum += double(t.terms.terms());
  return model.tensors.empty() ? 0 : sum / double(model.tensors.size());
}

struct Row {
  std::string path, camera;
  double terms = 0, medianMs = 0, p90Ms = 0;
  double planMs = 0, gpuMs = 0; // medians: CPU planning and recording; submission to completion
  double texturesUsed = 0, texturesDecoded = 0;
  double workingMiB = 0;
};

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(p * double(v.size() - 1) + 0.5))];
}

} // namespace

Command addBenchRenderCommand(CLI::App& root) {
  struct Options {
    std::string model, csv;
    std::vector<int> size{1280, 720};
    int frames = 20, warmup = 3;
    double degreesPerFrame = 2, azimuth = 15, elevation = 20;
    std::vector<size_t> terms;
    std::vector<std::string> paths{"decode", "factored"};
    bool validate = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* bench = root.get_subcommand("bench");
  CLI::App* app = bench->add_subcommand("render", "Milliseconds per frame of a compressed model: decode and factored paths, "
                                                  "still and moving camera");
  app->add_option("model", o->model, "Compressed model (btfx compress)")->required();
  app->add_option("--size", o->size, "Frame width and height")->expected(2)->capture_default_str()->check(CLI::Range(16, 8192));
  app->add_option("--frames", o->frames, "Timed frames per row (the median is reported)")->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app->add_option("--warmup", o->warmup, "Untimed frames before each row")->capture_default_str()->check(CLI::Range(0, 1000));
  app->add_option("--degrees-per-frame", o->degreesPerFrame, "Camera orbit per frame for the moving rows")->capture_default_str();
  app->add_option("--azimuth", o->azimuth, "Camera azimuth (degrees, object frame) of the first frame")->capture_default_str();
  app->add_option("--elevation", o->elevation, "Camera elevation (degrees)")->capture_default_str()->check(CLI::Range(-89.0, 89.0));
  app->add_option("--terms", o->terms, "Also time the model cut to each of these term counts")->check(CLI::Range(1, 4096));
  app->add_option("--paths", o->paths, "Render paths to time")->capture_default_str()
      ->check(CLI::IsMember({"decode", "factored"}));
  app->add_option("--csv", o->csv, "Also write the table as CSV here");
  app->add_flag("--validate", o->validate, "Run with the Vulkan validation layer (slower)");
  return {app, [o] {
            const format::Model full = format::readModel(o->model).take();
            engine::DeviceOptions options;
            options.validation = o->validate;
            auto device = engine::Device::create(options).take();
            const int width = o->size[0], height = o->size[1];

            // A camera orbiting the model's bounding sphere, filling the frame.
            glm::dvec3 lo(1e30), hi(-1e30);
            for (size_t i = 0; i + 2 < full.mesh.positions.size(); i += 3) {
              const glm::dvec3 p(full.mesh.positions[i], full.mesh.positions[i + 1], full.mesh.positions[i + 2]);
              lo = glm::min(lo, p), hi = glm::max(hi, p);
            }
            const glm::dvec3 centre = 0.5 * (lo + hi);
            const double radius = std::max(1e-6, 0.5 * glm::length(hi - lo));
            const double fov = 35, distance = 1.05 * radius / std::sin(0.5 * fov * std::numbers::pi / 180);

            std::vector<size_t> termCounts = o->terms;
            termCounts.insert(termCounts.begin(), 0); // 0: the model as stored
            std::vector<Row> rows;
            const double allTexturesMiB = double(full.polygonCount() * full.grid.textures() * full.channels * full.grid.texels) *
                                          4.0 / (1 << 20);
            for (const size_t k : termCounts) {
              const format::Model model = k == 0 ? full : truncated(full, k);
              engine::ModelTextureSource source(*device, model);
              for (const engine::RenderPath path : {engine::RenderPath::Decode, engine::RenderPath::Factored})
                for (const bool moving : {false, true}) {
                  if (std::find(o->paths.begin(), o->paths.end(), engine::renderPathName(path)) == o->paths.end()) continue;
                  engine::BtfModelPass pass(*device, source, path, engine::cacheSlotsFor(source, false));
                  engine::RenderTarget target(*device, uint32_t(width), uint32_t(height));
                  engine::FrameContext frames(*device, 1); // one frame at a time: planning and GPU timed apart
                  std::vector<double> ms, planMs, gpuMs, used, decoded;
                  for (int f = 0; f < o->warmup + o->frames; ++f) {
                    const double azimuth = o->azimuth + (moving ? o->degreesPerFrame * f : 0);
                    engine::BtfView view;
                    view.camera = engine::lookAtCamera(centre + distance * direction(azimuth, o->elevation), centre, {0, 1, 0}, fov,
                                                       width, height);
                    view.camera.nearPlane = std::max(1e-3 * distance, distance - 1.5 * radius);
                    view.camera.farPlane = distance + 1.5 * radius;
                    view.lightDirection = direction(60, 40);
                    const auto t0 = std::chrono::steady_clock::now();
                    const engine::ViewFrame frame(source, view);
                    engine::FrameStats stats;
                    auto recorded = t0;
                    engine::Frame& fr = frames.begin();
                    stats = pass.prepare(fr, frame.conditions);
                    target.begin(fr.cmd(), view.background);
                    pass.draw(fr, frame.objectToClip);
                    target.end(fr.cmd());
                    recorded = std::chrono::steady_clock::now();
                    frames.submit();
                    frames.wait();
                    const auto t1 = std::chrono::steady_clock::now();
                    if (f < o->warmup) continue;
                    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
                    planMs.push_back(std::chrono::duration<double, std::milli>(recorded - t0).count());
                    gpuMs.push_back(std::chrono::duration<double, std::milli>(t1 - recorded).count());
                    used.push_back(double(stats.texturesUsed));
                    decoded.push_back(double(stats.texturesDecoded));
                  }
                  Row r;
                  r.path = engine::renderPathName(path);
                  r.camera = moving ? "moving" : "still";
                  r.terms = meanTerms(model);
                  r.medianMs = percentile(ms, 0.5);
                  r.p90Ms = percentile(ms, 0.9);
                  r.planMs = percentile(planMs, 0.5);
                  r.gpuMs = percentile(gpuMs, 0.5);
                  r.texturesUsed = percentile(used, 0.5);
                  r.texturesDecoded = 0;
                  for (double d : decoded) r.texturesDecoded += d / double(decoded.size()); // the mean: decodes come in bursts
                  r.workingMiB = double(pass.workingBytes()) / (1 << 20);
                  rows.push_back(r);
                  std::printf("%-8s %-6s K %6.1f  %8.1f ms median (p90 %.1f; plan %.1f, gpu %.1f)  %6.1f fps  textures used %.0f "
                              "decoded %.1f/frame  working %.1f MiB\n",
                              r.path.c_str(), r.camera.c_str(), r.terms, r.medianMs, r.p90Ms, r.planMs, r.gpuMs, 1000.0 / r.medianMs,
                              r.texturesUsed, r.texturesDecoded, r.workingMiB);
                  std::fflush(stdout);
                }
            }
            std::printf("model %s: %zu polygons, %zu channels, %zu texels x %zu textures; %dx%d frames on %s; decoding every "
                        "texture would take %.1f MiB\n",
                        o->model.c_str(), full.polygonCount(), size_t(full.channels), size_t(full.grid.texels),
                        size_t(full.grid.textures()), width, height, device->properties().deviceName, allTexturesMiB);
            if (device->validationMessageCount() != 0)
              throw Failure(runtimeError(std::to_string(device->validationMessageCount()) + " Vulkan validation messages"));
            if (!o->csv.empty()) {
              std::string csv = "path,camera,mean_terms,median_ms,p90_ms,plan_ms,gpu_ms,fps,textures_used,textures_decoded,working_mib\n";
              char line[256];
              for (const Row& r : rows) {
                std::snprintf(line, sizeof line, "%s,%s,%.2f,%.3f,%.3f,%.3f,%.3f,%.2f,%.0f,%.0f,%.3f\n", r.path.c_str(), r.camera.c_str(),
                              r.terms, r.medianMs, r.p90Ms, r.planMs, r.gpuMs, 1000.0 / r.medianMs, r.texturesUsed, r.texturesDecoded,
                              r.workingMiB);
                csv += line;
              }
              writeFileAtomic(o->csv, std::as_bytes(std::span(csv.data(), csv.size())));
            }
          }};
}

} // namespace btfx::cli
