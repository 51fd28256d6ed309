#pragma once
// The demo: the whole pipeline on the built-in post box (and, when asked, the can and the bear), each
// stage timed against its error. The virtual platform photographs each object (small rig), acquisition
// turns the photographs into a raw BTF database, compression into a model, and the engine renders the
// model at a captured and at a novel condition, each compared with the platform's noise-free ground
// truth; the paper's Table 2 runs on synthetic polygons beside it, and the GPU decode is checked against
// the CPU's.
// Files under the output folder: per object (demoObjectFiles) capture/ and capture-truth/, post.btfdb
// (+ .ply), post.btfm, post_lattice_0.png, post_novel_0.png for the post box; capture-can/, can.btfm, ...
// for the others; then table2.csv, lit_mesh.png, scene.json (the post box composed with CG meshes,
// scenes/README.md; when the post box is among the objects) and its frames scene_0000.png and
// scene_0001.png, report.csv.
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
  std::vector<std::string> objects{"postbox"}; // built-in objects (capture/objects): postbox, can, bear
  int width = 640, height = 480; // the lit mesh's image; the capture's images are half the smaller side
  size_t polygons = 12;          // synthetic polygons for the compression stages (the paper used 100)
  int meshPolygons = 1000;       // polygons of each acquired mesh (the paper used 5000)
  bool validation = false;       // the Vulkan validation layer (always on in a debug build)
  bool objectsOnly = false;      // only the per-object stages: no Table 2, GPU decode check, lit mesh or scene
};

struct DemoReport {
  std::vector<DemoStage> stages;
  uint32_t validationMessages = 0;
};

// Every stage in order, on a device made for the run (its creation is the first stage); writes the
// files above. `print` (may be empty) gets the text the run shows as it goes (the Table 2 table).
DemoReport runDemo(const DemoOptions& options, const std::function<void(const std::string&)>& print = {});

// Where one object's files go: the post box as capture/, capture-truth/, post.btfdb, post.btfm,
// post_<view>.png; any other object NAME as capture-NAME/, capture-NAME-truth/, NAME.btfdb, ...
struct DemoObjectFiles {
  std::string object, stem;
  std::filesystem::path capture, truth, database, model;
  std::filesystem::path image(const std::string& view) const; // the render at a truth view
};
DemoObjectFiles demoObjectFiles(const std::filesystem::path& out, const std::string& object);

// The stages, each on its part of the output folder:
// The virtual capture platform: the object on the small rig, `size` pixels square -> f.capture.
DemoStage synthStage(const DemoObjectFiles& f, int size);
// Acquisition of f.capture into f.database with `polygons` polygons, checked with the truth.
DemoStage acquireStage(const DemoObjectFiles& f, int polygons);
// Compression of f.database by 3D TPE at the paper's threshold -> f.model.
DemoStage compressStage(const DemoObjectFiles& f);
// f.model rendered at the condition of the truth view `view` -> f.image(view), compared where the
// model covers the frame with the platform's noise-free image.
DemoStage renderTruthStage(const engine::Device& device, const DemoObjectFiles& f, const std::string& view);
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
