#include "bench/render_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "bench/orbit.h"
#include "bench/percentile.h"
#include "format/model_file.h"
#include "engine/render/btf_view.h"
#include "engine/vk/device.h"
#include "engine/vk/gpu_timer.h"
#include "engine/vk/render_target.h"

namespace btfx::bench {
namespace {

double meanTerms(const format::Model& model) {
  double sum = 0;
  for (const format::ModelChannel& t : model.tensors) sum += double(t.terms.terms());
  return model.tensors.empty() ? 0 : sum / double(model.tensors.size());
}

// One row: warm-up frames, then timed frames of `path`, the camera still or orbiting.
RenderBenchRow timeRow(const engine::Device& device, engine::TextureSource& source, double terms, engine::RenderPath path, bool moving,
                       const Orbit& orbit, const RenderBenchOptions& o) {
  engine::BtfModelPass pass(device, source, path, engine::cacheSlotsFor(source, false));
  pass.setPrefetch({.enabled = o.prefetch});
  engine::RenderTarget target(device, uint32_t(o.width), uint32_t(o.height));
  engine::FrameContext frames(device, 1); // one frame at a time: planning and GPU timed apart
  engine::GpuTimer timer(device, 3);      // the decode's dispatches, then the draw
  std::vector<double> ms, planMs, gpuMs, decodeMs, drawMs, used, decoded, ahead;
  double coldMs = 0, coldDecoded = 0;
  for (int f = 0; f < o.warmup + o.frames; ++f) {
    const engine::BtfView view = orbit.view(o.azimuth + (moving ? o.degreesPerFrame * f : 0), o.elevation, o.width, o.height);
    const auto t0 = std::chrono::steady_clock::now();
    const engine::ViewFrame frame(source, view);
    engine::FrameStats stats;
    auto recorded = t0;
    engine::Frame& fr = frames.begin();
    timer.reset(fr.cmd());
    timer.mark(fr.cmd(), 0);
    stats = pass.prepare(fr, frame.conditions);
    timer.mark(fr.cmd(), 1);
    target.begin(fr.cmd(), view.background);
    pass.draw(fr, frame.objectToClip);
    target.end(fr.cmd());
    timer.mark(fr.cmd(), 2);
    recorded = std::chrono::steady_clock::now();
    frames.submit();
    frames.wait();
    const auto t1 = std::chrono::steady_clock::now();
    if (f == 0) coldMs = std::chrono::duration<double, std::milli>(t1 - t0).count(), coldDecoded = double(stats.texturesDecoded);
    if (f < o.warmup) continue;
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    planMs.push_back(std::chrono::duration<double, std::milli>(recorded - t0).count());
    gpuMs.push_back(std::chrono::duration<double, std::milli>(t1 - recorded).count());
    const std::vector<double> passes = timer.intervalsMs();
    decodeMs.push_back(passes[0]);
    drawMs.push_back(passes[1]);
    used.push_back(double(stats.texturesUsed));
    decoded.push_back(double(stats.texturesDecoded));
    ahead.push_back(double(stats.texturesAhead));
  }
  RenderBenchRow r;
  r.path = engine::renderPathName(path);
  r.camera = moving ? "moving" : "still";
  r.terms = terms;
  r.medianMs = percentile(ms, 0.5);
  r.p90Ms = percentile(ms, 0.9);
  r.p99Ms = percentile(ms, 0.99);
  r.worstMs = *std::max_element(ms.begin(), ms.end());
  r.planMs = percentile(planMs, 0.5);
  r.gpuMs = percentile(gpuMs, 0.5);
  r.decodeGpuMs = percentile(decodeMs, 0.5);
  r.drawGpuMs = percentile(drawMs, 0.5);
  r.texturesUsed = percentile(used, 0.5);
  for (double d : decoded) r.texturesDecoded += d / double(decoded.size());
  for (double d : ahead) r.texturesAhead += d / double(ahead.size());
  r.workingMiB = double(pass.workingBytes()) / (1 << 20);
  r.gpuMiB = double(pass.gpuBytes()) / (1 << 20);
  r.coldMs = coldMs, r.coldDecoded = coldDecoded;
  return r;
}

} // namespace

format::Model truncatedModel(const format::Model& model, size_t terms) {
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

namespace {

// Every row of one source: each path of options.paths, a still and then a moving camera.
// `afterFirst` (may be empty) runs after the first row.
void timeRows(const engine::Device& device, engine::TextureSource& source, double terms, const Orbit& orbit,
              const RenderBenchOptions& options, RenderBenchResult& result, const std::function<void(const RenderBenchRow&)>& onRow,
              const std::function<void()>& afterFirst = {}) {
  bool first = true;
  for (const engine::RenderPath path : {engine::RenderPath::Decode, engine::RenderPath::Factored})
    for (const bool moving : {false, true}) {
      if (std::find(options.paths.begin(), options.paths.end(), engine::renderPathName(path)) == options.paths.end()) continue;
      if (std::find(options.cameras.begin(), options.cameras.end(), moving ? "moving" : "still") == options.cameras.end()) continue;
      result.rows.push_back(timeRow(device, source, terms, path, moving, orbit, options));
      if (onRow) onRow(result.rows.back());
      if (first && afterFirst) afterFirst();
      first = false;
    }
}

RenderBenchResult startResult(const engine::Device& device, const format::Model& info) {
  RenderBenchResult result;
  result.deviceName = device.name();
  result.allTexturesMiB = double(info.polygonCount() * info.grid.textures() * info.channels * info.grid.texels) * 4.0 / (1 << 20);
  return result;
}

} // namespace

RenderBenchResult runRenderBench(const engine::Device& device, const format::Model& full, const RenderBenchOptions& options,
                                 const std::function<void(const RenderBenchRow&)>& onRow) {
  RenderBenchResult result = startResult(device, full);
  const Orbit orbit(full.mesh);
  std::vector<size_t> termCounts{0}; // 0: the model as stored
  termCounts.insert(termCounts.end(), options.terms.begin(), options.terms.end());
  for (const size_t k : termCounts) {
    const format::Model model = k == 0 ? full : truncatedModel(full, k);
    engine::ModelTextureSource source(device, model);
    timeRows(device, source, meanTerms(model), orbit, options, result, onRow);
  }
  return result;
}

RenderBenchResult runRenderBench(const engine::Device& device, const std::filesystem::path& path, const RenderBenchOptions& options,
                                 const std::function<void(const RenderBenchRow&)>& onRow) {
  auto file = format::ModelFile::open(path).take();
  RenderBenchResult result = startResult(device, file->info());
  const Orbit orbit(file->info().mesh);
  double terms = 0; // mean over the colour tensors, as meanTerms counts
  const size_t tensors = file->polygonCount() * file->info().channels;
  for (size_t i = 0; i < tensors; ++i) terms += double(file->shape(i).terms);
  terms /= double(std::max<size_t>(1, tensors));
  std::optional<format::Model> full; // for the cut models, read whole once
  if (!options.terms.empty()) full = file->decodeAll().take();
  {
    // The file, read as frames draw it: the first row's cold first frame reads what it draws, as a viewer's
    // first frame does; the other rows time frames of a model read whole (frame rates, not loading).
    engine::ModelTextureSource source(device, std::move(file));
    timeRows(device, source, terms, orbit, options, result, onRow, [&] { source.gpuModel()->ensureAll(); });
  }
  for (const size_t k : options.terms) {
    const format::Model model = truncatedModel(*full, k);
    engine::ModelTextureSource source(device, model);
    timeRows(device, source, meanTerms(model), orbit, options, result, onRow);
  }
  return result;
}

std::string formatRenderBenchRow(const RenderBenchRow& r) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%-8s %-6s K %6.1f  %8.1f ms median (p90 %.1f, p99 %.1f, worst %.1f; plan %.1f, gpu %.1f)  %6.1f fps  "
                "textures used %.0f decoded %.1f/frame (%.1f ahead)  working %.1f MiB  GPU memory %.1f MiB  cold first frame %.1f ms (%.0f decoded)\n",
                r.path.c_str(), r.camera.c_str(), r.terms, r.medianMs, r.p90Ms, r.p99Ms, r.worstMs, r.planMs, r.gpuMs,
                1000.0 / r.medianMs, r.texturesUsed, r.texturesDecoded, r.texturesAhead, r.workingMiB, r.gpuMiB, r.coldMs, r.coldDecoded);
  return line;
}

std::string formatRenderBenchSummary(const std::string& modelName, const format::Model& model, const RenderBenchOptions& options,
                                     const RenderBenchResult& result) {
  // The model's name is a path of any length.
  char tail[512];
  std::snprintf(tail, sizeof tail,
                ": %zu polygons, %zu channels, %zu texels x %zu textures; %dx%d frames on %s; decoding every texture "
                "would take %.1f MiB\n",
                model.polygonCount(), size_t(model.channels), size_t(model.grid.texels), size_t(model.grid.textures()),
                options.width, options.height, result.deviceName.c_str(), result.allTexturesMiB);
  return "model " + modelName + tail;
}

std::string formatRenderBenchCsv(const std::vector<RenderBenchRow>& rows) {
  std::string csv = "path,camera,mean_terms,median_ms,p90_ms,p99_ms,worst_ms,plan_ms,gpu_ms,fps,textures_used,"
                    "textures_decoded,textures_ahead,working_mib,gpu_mib,cold_ms,cold_decoded\n";
  char line[320];
  for (const RenderBenchRow& r : rows) {
    std::snprintf(line, sizeof line, "%s,%s,%.2f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.2f,%.0f,%.0f,%.1f,%.3f,%.3f,%.3f,%.0f\n",
                  r.path.c_str(), r.camera.c_str(), r.terms, r.medianMs, r.p90Ms, r.p99Ms, r.worstMs, r.planMs, r.gpuMs,
                  1000.0 / r.medianMs, r.texturesUsed, r.texturesDecoded, r.texturesAhead, r.workingMiB, r.gpuMiB, r.coldMs, r.coldDecoded);
    csv += line;
  }
  return csv;
}

} // namespace btfx::bench
