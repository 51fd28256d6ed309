#include "bench/demo.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include <nlohmann/json.hpp>

#include "acquire/acquire.h"
#include "base/atomic_file.h"
#include "bench/synthetic_btf.h"
#include "bench/table2_bench.h"
#include "capture/synth/synth.h"
#include "compress/polygon_compressor.h"
#include "engine/render/btf_view.h"
#include "engine/render/gpu_model.h"
#include "engine/render/lit_mesh_pass.h"
#include "engine/render/model_decode_pass.h"
#include "scene/scene_renderer.h"
#include "engine/vk/device.h"
#include "format/btf_database.h"
#include "format/model_format.h"
#include "image/image_diff.h"

namespace btfx::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string formatted(const char* fmt, double a, double b = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

} // namespace

std::filesystem::path DemoObjectFiles::image(const std::string& view) const {
  return model.parent_path() / (stem + "_" + view + ".png");
}

DemoObjectFiles demoObjectFiles(const fs::path& out, const std::string& object) {
  const bool post = object == "postbox";
  DemoObjectFiles f;
  f.object = object;
  f.stem = post ? "post" : object;
  f.capture = out / (post ? "capture" : "capture-" + object);
  f.truth = f.capture.string() + "-truth";
  f.database = out / (f.stem + ".btfdb");
  f.model = out / (f.stem + ".btfm");
  return f;
}

DemoStage synthStage(const DemoObjectFiles& f, int size) {
  capture::SynthOptions o;
  o.object = f.object;
  o.output = f.capture;
  o.rig = "small";
  o.scan = true; // acquire aligns it as the geometry: the hull of 8 views misses the post box's rim and base
  o.width = o.height = size;
  const auto t0 = Clock::now();
  const capture::SynthReport r = capture::runSynth(o);
  return {"synth " + f.object + ", small rig, " + std::to_string(r.images) + " images " + std::to_string(size) + "px and a range scan", msSince(t0),
          std::to_string(r.missing) + " slots missing as listed"};
}

std::vector<DemoStage> table2Stage(const fs::path& out, size_t polygons, const std::function<void(const std::string&)>& print) {
  BenchOptions o;
  o.polygons = polygons;
  o.plainPolygons = 0;
  const auto t0 = Clock::now();
  const std::vector<BenchRow> rows = runTable2(o);
  const double total = msSince(t0);
  writeTextAtomic(out / "table2.csv", formatTable2Csv(rows));
  if (print) print(formatTable2(rows) + "\n");
  std::vector<DemoStage> stages;
  for (const BenchRow& r : rows)
    stages.push_back({"compress " + r.method + ": " + formatted("%.1f terms, %.0f bytes/channel", r.averageTerms, r.averageBytes),
                      r.msPerTensor, formatted("|R|/|A| = %.4f, R^2/target = %.2f", r.approximationRate, r.residualToTarget)});
  stages.push_back({"compress Table 2 total (" + std::to_string(polygons) + " polygons, all methods)", total, "see table2.csv"});
  return stages;
}

DemoStage modelDecodeStage(const engine::Device& device, uint32_t polygons) {
  SyntheticBtfOptions data;
  format::Model model;
  model.grid = data.grid;
  model.channels = uint32_t(data.channels);
  std::vector<std::vector<double>> cpu;
  for (uint32_t p = 0; p < polygons; ++p) {
    const format::PolygonTextures t = syntheticPolygon(data, p);
    for (format::ModelChannel& c : compress::compressPolygon(t, compress::paperChannelOptions(format::Method::Tpe3), "demo")) {
      cpu.push_back(compress::decodeModelChannel(data.grid, c));
      model.tensors.push_back(std::move(c));
    }
    model.mesh.positions.insert(model.mesh.positions.end(), {0, 0, 0, 1, 0, 0, 0, 1, 0});
    model.mesh.indices.insert(model.mesh.indices.end(), {3 * p, 3 * p + 1, 3 * p + 2});
  }
  const engine::GpuModel gpuModel(device, model);
  engine::ModelDecodePass pass(device);
  // The 27 textures a frame needs per polygon: nine view x light samples at each of three vertices.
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
          ms, formatted("max |gpu - cpu| = %.2e (8-bit levels)", worst)};
}

DemoStage acquireStage(const DemoObjectFiles& f, int polygons) {
  acquire::AcquireOptions o;
  o.geometry.targetPolygons = polygons;
  o.truth = f.truth;
  const auto t0 = Clock::now();
  const acquire::AcquireReport r = acquire::runAcquire(f.capture, f.database, o);
  std::string error = "-";
  if (r.truth)
    error = formatted("mesh Chamfer %.2f%% of radius, texture RMS %.1f codes", r.truth->mesh.percent(), r.truth->textures.rmsCodes) +
            formatted(" (%.0f%% of textures missing)", 100 * r.truth->textures.missingFraction);
  return {"acquire " + f.object + ": " + std::to_string(r.images) + " images -> " + std::to_string(r.textures.polygons) + " polygons (" +
              formatted("peak %.0f MiB", r.peakMiB) + ")",
          msSince(t0), error};
}

DemoStage compressStage(const DemoObjectFiles& f) {
  const auto t0 = Clock::now();
  format::DatabaseReader db = format::DatabaseReader::open(f.database).take();
  compress::CompressOptions options;
  options.channel = compress::paperChannelOptions(format::Method::Tpe3);
  const format::Model model = compress::compressDatabase(db, options);
  format::writeModel(f.model, model);
  double terms = 0, bytes = 0, residual = 0, target = 0;
  for (const format::ModelChannel& c : model.tensors) {
    terms += double(c.terms.terms()) / double(model.tensors.size());
    bytes += double(compress::storedBytes(c)) / double(model.polygonCount());
    residual += c.residualSquared, target += c.targetSquared;
  }
  return {"compress tpe3 " + (f.object == "postbox" ? std::string() : f.object + " ") + std::to_string(model.polygonCount()) + " polygons: " +
              formatted("%.1f terms, %.0f bytes/polygon", terms, bytes),
          msSince(t0), formatted("R^2/target = %.2f", target > 0 ? residual / target : 0)};
}

DemoStage renderTruthStage(const engine::Device& device, const DemoObjectFiles& f, const std::string& view) {
  const fs::path truth = f.truth / "views";
  engine::BtfView btfView = scene::firstObjectView(scene::readScene(truth / (view + ".json")), 0.0);
  btfView.background[3] = 0.0f;
  const format::Model model = format::readModel(f.model).take();
  const auto t0 = Clock::now();
  const image::ImageData image = engine::renderBtfModel(device, model, btfView);
  const double ms = msSince(t0);
  image::writeImage(f.image(view), image);
  image::DiffTolerance covered;
  covered.coveredOnly = true;
  const image::DiffReport r = image::compareImages(image, image::readImage(truth / (view + ".png")), covered);
  return {"render " + (f.object == "postbox" ? std::string("post box") : f.object) + " at " + view + " (" + std::to_string(image.width) + "x" + std::to_string(image.height) + ")", ms,
          formatted("PSNR %.1f dB vs ground truth over %.0f covered pixels", r.psnr, double(r.comparedPixels))};
}

DemoStage litMeshStage(const engine::Device& device, const fs::path& out, int width, int height) {
  const auto t0 = Clock::now();
  const image::ImageData image = engine::renderLitMesh(device, engine::defaultLitMeshScene(width, height));
  image::writeImage(out / "lit_mesh.png", image);
  return {"render lit mesh " + std::to_string(width) + "x" + std::to_string(height), msSince(t0), "-"};
}

// The scene the demo ends with (scenes/README.md): the post box model on a CG table beside a metal ball,
// an orbiting camera, a light that moves, the turntable turning; the table's top is at the model's
// lowest point.
nlohmann::json composedScene(const format::Mesh& mesh, int width, int height) {
  float low = 0, high = 0, radius = 0;
  for (size_t v = 0; v < mesh.vertexCount(); ++v) {
    const float* p = &mesh.positions[3 * v];
    low = std::min(low, p[1]), high = std::max(high, p[1]);
    radius = std::max(radius, std::sqrt(p[0] * p[0] + p[2] * p[2]));
  }
  const double size = std::max(double(high - low), 2.0 * radius), mid = 0.5 * (low + high);
  using J = nlohmann::json;
  const auto keys = [](double a, double b) { return J{{"keys", J::array({J::array({0, a}), J::array({1, b})})}}; };
  J camera = {{"name", "orbit"}};
  camera["orbit"] = {{"target", {0, mid, 0}}, {"radius", 3.0 * size}, {"elevation_deg", 20}, {"azimuth_deg", keys(20, 60)}, {"fov_y_deg", 40}};
  J light = {{"azimuth_deg", keys(-40, 40)}, {"elevation_deg", 50}, {"color", {1, 0.95, 0.9}}};
  J object = {{"name", "post box"}, {"model", "post.btfm"}, {"turntable_deg", keys(0, 30)}};
  J table = {{"name", "table"}, {"translation", {0, low - 0.05 * size, 0}}};
  table["primitive"]["box"] = {2.4 * size, 0.1 * size, 1.8 * size};
  table["material"] = {{"base_color", {0.45, 0.3, 0.18}}, {"roughness", 0.6}};
  J ball = {{"name", "ball"}, {"translation", {0.8 * size, low + 0.22 * size, 0.35 * size}}};
  ball["primitive"]["sphere"] = 0.22 * size;
  ball["material"] = {{"base_color", {0.9, 0.9, 0.92}}, {"roughness", 0.2}, {"metallic", 1.0}};
  J scene = {{"version", 2}, {"image_size", {width, height}}, {"background", {0.05, 0.06, 0.08}}, {"ambient", {0.05, 0.05, 0.06}}};
  scene["cameras"] = J::array({camera});
  scene["lights"] = J::array({light});
  scene["objects"] = J::array({object});
  scene["meshes"] = J::array({table, ball});
  scene["animation"] = {{"fps", 1}};
  return scene;
}

DemoStage composedSceneStage(const engine::Device& device, const fs::path& out, int width, int height) {
  const format::Model model = format::readModel(out / "post.btfm").take();
  writeTextAtomic(out / "scene.json", composedScene(model.mesh, width, height).dump(2) + "\n");
  const auto t0 = Clock::now();
  scene::SceneRenderer renderer(device, scene::readScene(out / "scene.json"), {});
  for (int frame = 0; frame < 2; ++frame)
    image::writeImage(out / ("scene_000" + std::to_string(frame) + ".png"), renderer.render(double(frame)));
  return {"render composed scene.json (post box on a CG table, 2 frames) " + std::to_string(width) + "x" + std::to_string(height),
          msSince(t0), "-"};
}

DemoReport runDemo(const DemoOptions& o, const std::function<void(const std::string&)>& print) {
  fs::create_directories(o.out);
  DemoReport report;
  std::vector<DemoStage>& stages = report.stages;
  engine::DeviceOptions options;
  options.validation = o.validation || engine::kValidationByDefault;
  const auto t0 = Clock::now();
  auto device = engine::Device::create(options).take();
  stages.push_back({"vulkan device: " + device->name(), msSince(t0), "-"});

  for (const std::string& object : o.objects) {
    const DemoObjectFiles f = demoObjectFiles(o.out, object);
    stages.push_back(synthStage(f, std::min(o.width, o.height) / 2));
    stages.push_back(acquireStage(f, o.meshPolygons));
    stages.push_back(compressStage(f));
    stages.push_back(renderTruthStage(*device, f, "lattice_0"));
    stages.push_back(renderTruthStage(*device, f, "novel_0"));
  }
  if (!o.objectsOnly) {
    for (DemoStage& s : table2Stage(o.out, o.polygons, print)) stages.push_back(std::move(s));
    stages.push_back(modelDecodeStage(*device, uint32_t(std::min<size_t>(o.polygons, 64))));
    stages.push_back(litMeshStage(*device, o.out, o.width, o.height));
    if (std::find(o.objects.begin(), o.objects.end(), "postbox") != o.objects.end())
      stages.push_back(composedSceneStage(*device, o.out, o.width, o.height));
  }

  writeTextAtomic(o.out / "report.csv", demoReportCsv(stages));
  report.validationMessages = device->validationMessageCount();
  return report;
}

std::string formatDemoStages(const std::vector<DemoStage>& stages) {
  std::string out;
  char line[1024];
  std::snprintf(line, sizeof line, "%-72s %10s  %s\n", "stage", "ms", "error");
  out += line;
  for (const DemoStage& s : stages) {
    std::snprintf(line, sizeof line, "%-72s %10.2f  ", s.name.c_str(), s.milliseconds);
    out += line + s.error + "\n";
  }
  return out;
}

std::string demoReportCsv(const std::vector<DemoStage>& stages) {
  std::string report = "stage,milliseconds,error\n";
  for (const DemoStage& s : stages) report += "\"" + s.name + "\"," + std::to_string(s.milliseconds) + ",\"" + s.error + "\"\n";
  return report;
}

} // namespace btfx::bench
