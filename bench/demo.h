#pragma once
// The demo: the whole pipeline on the built-in post box, each stage timed against its error. The virtual
// platform photographs it (small rig), acquisition turns the photographs into a raw BTF database,
// compression into a model, and the engine renders the model at a captured and at a novel condition,
// each compared with the platform's noise-free ground truth; the paper's Table 2 runs on synthetic
// polygons beside it, and the GPU decode is checked against the CPU's.
// Files under the output folder: capture/ and capture-truth/, post.btfdb (+ .ply), post.btfm,
// post_lattice_0.png, post_novel_0.png, table2.csv, lit_mesh.png, scene.json (the post box composed with
// CG meshes, scenes/README.md) and its frames scene_0000.png and scene_0001.png, report.csv.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace btfx::engine {
class Device;
}

namespace btfx::bench {

struct DemoStage {
  std::string name;
  double milliseconds = 0;
  std::string error; // how the stage's accuracy was measured, and the value ("-" where it is not)
};

struct DemoOptions {
  std::filesystem::path out = "btfx-demo";
  int width = 640, height = 480; // the lit mesh's image; the capture's images are half the smaller side
  size_t polygons = 12;          // synthetic polygons for the compression stages (the paper used 100)
  int meshPolygons = 1000;       // polygons of the acquired post box mesh (the paper used 5000)
  bool validation = false;       // the Vulkan validation layer (always on in a debug build)
};

struct DemoReport {
  std::vector<DemoStage> stages;
  uint32_t validationMessages = 0;
};

// Every stage in order, on a device made for the run (its creation is the first stage); writes the
// files above. `print` (may be empty) gets the text the run shows as it goes (the Table 2 table).
DemoReport runDemo(const DemoOptions& options, const std::function<void(const std::string&)>& print = {});

// The stages, each on its part of the output folder `out`:
// The virtual capture platform: the post box on the small rig, `size` pixels square -> out/capture.
DemoStage synthStage(const std::filesystem::path& out, int size);
// Acquisition of out/capture into out/post.btfdb with `polygons` polygons, checked with the truth.
DemoStage acquireStage(const std::filesystem::path& out, int polygons);
// Compression of out/post.btfdb by 3D TPE at the paper's threshold -> out/post.btfm.
DemoStage compressStage(const std::filesystem::path& out);
// out/post.btfm rendered at the condition of the truth view `view` -> out/post_<view>.png, compared
// where the model covers the frame with the platform's noise-free image.
DemoStage renderTruthStage(const engine::Device& device, const std::filesystem::path& out, const std::string& view);
// The paper's Table 2 on `polygons` synthetic polygons -> out/table2.csv, one stage per row and the total.
std::vector<DemoStage> table2Stage(const std::filesystem::path& out, size_t polygons,
                                   const std::function<void(const std::string&)>& print = {});
// A few synthetic polygons compressed by 3D TPE and decoded on the GPU, against the CPU decode.
DemoStage modelDecodeStage(const engine::Device& device, uint32_t polygons);
// The lit mesh scene -> out/lit_mesh.png.
DemoStage litMeshStage(const engine::Device& device, const std::filesystem::path& out, int width, int height);

// The stages as the console table and as report.csv.
std::string formatDemoStages(const std::vector<DemoStage>& stages);
std::string demoReportCsv(const std::vector<DemoStage>& stages);

} // namespace btfx::bench
