// btfx demo: the main job on the embedded default. The whole pipeline on the built-in post box: the
// virtual platform photographs it (small rig), acquisition turns the photographs into a raw BTF database,
// compression into a model, and the engine renders the model at a captured and at a novel condition,
// each compared with the platform's noise-free ground truth. Every stage reports its speed against its
// error (report.csv); the paper's Table 2 runs on synthetic polygons beside it.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "acquire/acquire.h"
#include "capture/synth/synth.h"
#include "format/btf_database.h"
#include "format/model_format.h"
#include "base/atomic_file.h"
#include "compress/polygon_compressor.h"
#include "bench/synthetic_btf.h"
#include "bench/table2_bench.h"
#include "cli/command.h"
#include "engine/render/decode_pass.h"
#include "engine/vk/device.h"
#include "engine/render/gpu_model.h"
#include "engine/render/lit_mesh_pass.h"
#include "image/image_diff.h"
#include "engine/render/model_decode_pass.h"
#include "engine/render/scene.h"

namespace btfx::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Stage {
  std::string name;
  double milliseconds;
  std::string error; // how the stage's accuracy was measured, and the value
};

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string format(const char* fmt, double a, double b = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

// The virtual capture platform: the post box on the small rig.
Stage synthStage(const fs::path& out, int size) {
  capture::SynthOptions o;
  o.object = "postbox";
  o.output = out / "capture";
  o.rig = "small";
  o.width = o.height = size;
  const auto t0 = Clock::now();
  const capture::SynthReport r = capture::runSynth(o);
  return {"synth postbox, small rig, " + std::to_string(r.images) + " images " + std::to_string(size) + "px", msSince(t0),
          std::to_string(r.missing) + " slots missing as listed"};
}

// The paper's Table 2 on synthetic polygons at the paper's sizes (136 x 36 x 72).
std::vector<Stage> table2Stage(const fs::path& out, size_t polygons) {
  bench::BenchOptions o;
  o.polygons = polygons;
  o.plainPolygons = 0;
  const auto t0 = Clock::now();
  const std::vector<bench::BenchRow> rows = bench::runTable2(o);
  const double total = msSince(t0);
  const std::string csv = bench::formatTable2Csv(rows);
  writeFileAtomic(out / "table2.csv", std::as_bytes(std::span(csv.data(), csv.size())));
  std::printf("%s\n", bench::formatTable2(rows).c_str());
  std::vector<Stage> stages;
  for (const bench::BenchRow& r : rows)
    stages.push_back({"compress " + r.method + ": " + format("%.1f terms, %.0f bytes/channel", r.averageTerms, r.averageBytes),
                      r.msPerTensor, format("|R|/|A| = %.4f, R^2/target = %.2f", r.approximationRate, r.residualToTarget)});
  stages.push_back({"compress Table 2 total (" + std::to_string(polygons) + " polygons, all methods)", total, "see table2.csv"});
  return stages;
}

// Compress a few synthetic polygons by 3D TPE, upload the model and decode, on the GPU, the 27 textures
// (nine view x light samples at each of three vertices) a frame needs per polygon, against the CPU decode.
Stage modelDecodeStage(const engine::Device& device, uint32_t polygons) {
  bench::SyntheticBtfOptions data;
  format::Model model;
  model.grid = data.grid;
  model.channels = uint32_t(data.channels);
  std::vector<std::vector<double>> cpu;
  for (uint32_t p = 0; p < polygons; ++p) {
    const format::PolygonTextures t = bench::syntheticPolygon(data, p);
    for (format::ModelChannel& c : compress::compressPolygon(t, compress::paperChannelOptions(format::Method::Tpe3), "demo")) {
      cpu.push_back(compress::decodeModelChannel(data.grid, c));
      model.tensors.push_back(std::move(c));
    }
    model.mesh.positions.insert(model.mesh.positions.end(), {0, 0, 0, 1, 0, 0, 0, 1, 0});
    model.mesh.indices.insert(model.mesh.indices.end(), {3 * p, 3 * p + 1, 3 * p + 2});
  }
  const engine::GpuModel gpuModel(device, model);
  engine::ModelDecodePass pass(device);
  std::mt19937 rng(5);
  std::vector<gpu::DecodeRequest> requests;
  for (uint32_t p = 0; p < polygons; ++p)
    for (uint32_t k = 0; k < 27; ++k)
      requests.push_back({p, uint32_t(rng() % data.grid.views()), uint32_t(rng() % data.grid.lights()), uint32_t(requests.size())});
  pass.decode(gpuModel, requests); // warm up: pipeline compilation
  const auto t0 = Clock::now();
  const std::vector<float> decoded = pass.decode(gpuModel, requests);
  const double ms = msSince(t0);
  const size_t texels = data.grid.texels, channels = data.channels;
  double worst = 0;
  for (const gpu::DecodeRequest& r : requests)
    for (size_t c = 0; c < channels; ++c)
      for (size_t t = 0; t < texels; ++t)
        worst = std::max(worst, std::abs(cpu[r.polygon * channels + c][(r.view * data.grid.lights() + r.light) * texels + t] -
                                         decoded[(r.slot * channels + c) * texels + t]));
  return {"gpu decode " + std::to_string(requests.size()) + " textures of a tpe3 model (" + std::to_string(polygons) +
              " polygons, RGB)",
          ms, format("max |gpu - cpu| = %.2e (8-bit levels)", worst)};
}

// Acquisition of the capture into a raw database, with the ground truth's accuracy.
Stage acquireStage(const fs::path& out, int polygons) {
  acquire::AcquireOptions o;
  o.geometry.targetPolygons = polygons;
  o.truth = out / "capture-truth";
  const auto t0 = Clock::now();
  const acquire::AcquireReport r = acquire::runAcquire(out / "capture", out / "post.btfdb", o);
  std::string error = "-";
  if (r.truth)
    error = format("mesh Chamfer %.2f%% of radius, texture RMS %.1f codes", r.truth->mesh.percent(), r.truth->textures.rmsCodes) +
            format(" (%.0f%% of textures missing)", 100 * r.truth->textures.missingFraction);
  return {"acquire " + std::to_string(r.images) + " images -> " + std::to_string(r.textures.polygons) + " polygons (" +
              format("peak %.0f MiB", r.peakMiB) + ")",
          msSince(t0), error};
}

// Compression of the database by 3D TPE at the paper's threshold.
Stage compressStage(const fs::path& out) {
  const auto t0 = Clock::now();
  format::DatabaseReader db = format::DatabaseReader::open(out / "post.btfdb").take();
  compress::CompressOptions options;
  options.channel = compress::paperChannelOptions(format::Method::Tpe3);
  const format::Model model = compress::compressDatabase(db, options);
  format::writeModel(out / "post.btfm", model);
  double terms = 0, bytes = 0, residual = 0, target = 0;
  for (const format::ModelChannel& c : model.tensors) {
    terms += double(c.terms.terms()) / double(model.tensors.size());
    bytes += double(compress::storedBytes(c)) / double(model.polygonCount());
    residual += c.residualSquared, target += c.targetSquared;
  }
  return {"compress tpe3 " + std::to_string(model.polygonCount()) + " polygons: " + format("%.1f terms, %.0f bytes/polygon", terms, bytes),
          msSince(t0), format("R^2/target = %.2f", target > 0 ? residual / target : 0)};
}

// The compressed post box rendered at a truth view's condition and compared, where the model covers
// the frame, with the platform's noise-free image.
Stage renderTruthStage(const engine::Device& device, const fs::path& out, const std::string& view) {
  const fs::path truth = out / "capture-truth" / "views";
  engine::Scene scene = engine::readScene(truth / (view + ".json"));
  scene.view.background[3] = 0.0f;
  const format::Model model = format::readModel(out / "post.btfm").take();
  const auto t0 = Clock::now();
  const image::ImageData image = engine::renderBtfModel(device, model, scene.view);
  const double ms = msSince(t0);
  image::writeImage(out / ("post_" + view + ".png"), image);
  image::DiffTolerance covered;
  covered.coveredOnly = true;
  const image::DiffReport r = image::compareImages(image, image::readImage(truth / (view + ".png")), covered);
  return {"render post box at " + view + " (" + std::to_string(image.width) + "x" + std::to_string(image.height) + ")", ms,
          format("PSNR %.1f dB vs ground truth over %.0f covered pixels", r.psnr, double(r.comparedPixels))};
}

} // namespace

Command addDemoCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand("demo", "Run the whole pipeline on the built-in default and write images and a report");
  struct Options {
    std::string out = "btfx-demo";
    std::vector<int> size{640, 480};
    size_t polygons = 12;
    int meshPolygons = 1000;
    bool validate = false;
  };
  auto o = std::make_shared<Options>();
  app->add_option("-o,--out", o->out, "Output folder")->capture_default_str();
  app->add_option("--size", o->size, "Image width and height")->expected(2)->capture_default_str()->check(CLI::Range(16, 8192));
  app->add_option("--polygons", o->polygons, "Synthetic polygons for the compression stages (the paper used 100)")
      ->capture_default_str()->check(CLI::Range(1, 100000));
  app->add_option("--mesh-polygons", o->meshPolygons, "Polygons of the acquired post box mesh (the paper used 5000)")
      ->capture_default_str()->check(CLI::Range(50, 100000));
  app->add_flag("--validate", o->validate, "Run with the Vulkan validation layer");
  return {app, [o] {
            const fs::path out = o->out;
            fs::create_directories(out);
            std::vector<Stage> stages;
            engine::DeviceOptions options;
            options.validation = o->validate || engine::kValidationByDefault;
            auto t0 = Clock::now();
            auto device = engine::Device::create(options).take();
            stages.push_back({"vulkan device: " + device->name(), msSince(t0), "-"});

            stages.push_back(synthStage(out, std::min(o->size[0], o->size[1]) / 2));
            stages.push_back(acquireStage(out, o->meshPolygons));
            stages.push_back(compressStage(out));
            stages.push_back(renderTruthStage(*device, out, "lattice_0"));
            stages.push_back(renderTruthStage(*device, out, "novel_0"));
            for (Stage& s : table2Stage(out, o->polygons)) stages.push_back(std::move(s));
            stages.push_back(modelDecodeStage(*device, uint32_t(std::min<size_t>(o->polygons, 64))));

            t0 = Clock::now();
            const image::ImageData image = engine::renderLitMesh(*device, engine::defaultLitMeshScene(o->size[0], o->size[1]));
            image::writeImage(out / "lit_mesh.png", image);
            stages.push_back({"render lit mesh " + std::to_string(o->size[0]) + "x" + std::to_string(o->size[1]), msSince(t0), "-"});

            std::string report = "stage,milliseconds,error\n";
            std::printf("%-72s %10s  %s\n", "stage", "ms", "error");
            for (const Stage& s : stages) {
              std::printf("%-72s %10.2f  %s\n", s.name.c_str(), s.milliseconds, s.error.c_str());
              report += "\"" + s.name + "\"," + std::to_string(s.milliseconds) + ",\"" + s.error + "\"\n";
            }
            writeFileAtomic(out / "report.csv", std::as_bytes(std::span(report.data(), report.size())));
            std::printf("wrote %s: capture/ (and capture-truth/), post.btfdb (+ .ply), post.btfm, post_lattice_0.png,\n"
                        "post_novel_0.png, table2.csv, lit_mesh.png, report.csv\n", out.c_str());
            if (device->validationMessageCount() != 0)
              throw Failure(runtimeError(std::to_string(device->validationMessageCount()) + " Vulkan validation messages"));
          }};
}

} // namespace btfx::cli
