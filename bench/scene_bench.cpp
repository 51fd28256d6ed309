#include "bench/scene_bench.h"

#include "bench/percentile.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "engine/render/shadow_map.h"
#include "engine/vk/device.h"
#include "scene/scene_renderer.h"

namespace btfx::bench {
namespace {

double median(std::vector<double> v) { return percentile(std::move(v), 0.5); }

size_t shadowed(const scene::Scene& s) {
  if (s.meshes.empty() && s.objects.size() < 2) return 0;
  return size_t(std::count_if(s.lights.begin(), s.lights.end(), [](const scene::LightDesc& l) { return l.shadows; }));
}

} // namespace

std::vector<SceneBenchRow> runSceneBench(const engine::Device& device, const scene::Scene& given, const SceneBenchOptions& o,
                                         const std::function<void(const SceneBenchRow&)>& onRow) {
  scene::Scene base = given;
  if (o.width > 0) base.width = o.width, base.height = o.height;
  scene::Scene alone = base;
  alone.meshes.clear();
  for (scene::LightDesc& l : alone.lights) l.shadows = false;
  scene::Scene more = base;
  if (!more.lights.empty()) {
    scene::LightDesc extra = more.lights.front();
    extra.direction = glm::dvec3(-extra.directionAt(0).x, extra.directionAt(0).y, extra.directionAt(0).z); // mirrored in x
    extra.intensity = 0.5;
    extra.shadows = true;
    more.lights.push_back(extra);
  }
  const std::vector<std::pair<std::string, const scene::Scene*>> variants = {
      {"objects alone", &alone}, {"scene", &base}, {"scene + 1 shadowed light", &more}};
  scene::RenderOptions options;
  options.path = o.path;
  std::vector<std::unique_ptr<scene::SceneRenderer>> renderers;
  for (const auto& v : variants) renderers.push_back(std::make_unique<scene::SceneRenderer>(device, *v.second, options));

  std::vector<SceneBenchRow> rows;
  for (const bool playing : {false, true}) {
    std::vector<std::vector<scene::SceneFrameStats>> stats(variants.size());
    for (int f = 0; f < o.warmup + o.frames; ++f)
      for (size_t v = 0; v < variants.size(); ++v) { // interleaved, frame by frame
        scene::SceneFrameStats s;
        (void)renderers[v]->render(playing ? double(f) / base.fps : 0.0, &s);
        if (f >= o.warmup) stats[v].push_back(s);
      }
    for (size_t v = 0; v < variants.size(); ++v) {
      SceneBenchRow r;
      r.variant = variants[v].first;
      r.camera = playing ? "playing" : "still";
      r.shadowedLights = shadowed(*variants[v].second);
      const auto field = [&](double scene::SceneFrameStats::*m) {
        std::vector<double> x;
        for (const scene::SceneFrameStats& s : stats[v]) x.push_back(s.*m);
        return x;
      };
      r.medianMs = median(field(&scene::SceneFrameStats::frameMs));
      r.p90Ms = percentile(field(&scene::SceneFrameStats::frameMs), 0.9);
      r.planMs = median(field(&scene::SceneFrameStats::planMs));
      r.decodeMs = median(field(&scene::SceneFrameStats::decodeMs));
      r.shadowMs = median(field(&scene::SceneFrameStats::shadowMs));
      r.meshMs = median(field(&scene::SceneFrameStats::meshMs));
      r.btfMs = median(field(&scene::SceneFrameStats::btfMs));
      rows.push_back(r);
      if (onRow) onRow(r);
    }
  }
  return rows;
}

std::string formatSceneBenchRow(const SceneBenchRow& r) {
  char line[512];
  std::snprintf(line, sizeof line,
                "%-26s %-8s shadowed lights %zu: %7.2f ms a frame (p90 %7.2f); plan %6.2f, GPU: decode %6.2f, shadows %6.2f, "
                "meshes %6.2f, captured %6.2f ms\n",
                r.variant.c_str(), r.camera.c_str(), r.shadowedLights, r.medianMs, r.p90Ms, r.planMs, r.decodeMs, r.shadowMs,
                r.meshMs, r.btfMs);
  return line;
}

std::string formatSceneBenchSummary(const std::vector<SceneBenchRow>& rows) {
  std::string out;
  for (const char* camera : {"still", "playing"}) {
    const SceneBenchRow *alone = nullptr, *scene = nullptr, *more = nullptr;
    for (const SceneBenchRow& r : rows) {
      if (r.camera != camera) continue;
      if (r.variant == "objects alone") alone = &r;
      if (r.variant == "scene") scene = &r;
      if (r.variant == "scene + 1 shadowed light") more = &r;
    }
    if (!alone || !scene || !more) continue;
    char line[600];
    std::snprintf(line, sizeof line,
                  "%s: the scene takes %.2fx the frame time of its captured objects alone (target <= 1.5x): the captured objects "
                  "%.2f ms, the CG meshes and shadows add %.2f ms; one more shadowed light adds %.2f ms (%.2f of it shadow maps)\n",
                  camera, scene->medianMs / std::max(alone->medianMs, 1e-9), alone->medianMs, scene->medianMs - alone->medianMs,
                  more->medianMs - scene->medianMs, more->shadowMs - scene->shadowMs);
    out += line;
  }
  // Where the GPU runs a render pass's draws only when the pass ends (lavapipe does), the timestamps
  // between draws put every draw under the first: the split above, by variant in wall-clock time, holds.
  if (!out.empty())
    out += "(per-pass GPU times inside one render pass, meshes then captured objects, are only as good as the driver's timestamps: "
           "lavapipe runs the pass's draws at its end, so \"meshes\" holds both; the split above is by variant)\n";
  return out;
}

std::string formatSceneBenchCsv(const std::vector<SceneBenchRow>& rows) {
  std::string out = "variant,camera,shadowed_lights,median_ms,p90_ms,plan_ms,decode_ms,shadow_ms,mesh_ms,btf_ms\n";
  for (const SceneBenchRow& r : rows) {
    char line[400];
    std::snprintf(line, sizeof line, "\"%s\",%s,%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", r.variant.c_str(), r.camera.c_str(),
                  r.shadowedLights, r.medianMs, r.p90Ms, r.planMs, r.decodeMs, r.shadowMs, r.meshMs, r.btfMs);
    out += line;
  }
  return out;
}

} // namespace btfx::bench
