#pragma once
// Milliseconds per frame of a compressed model, headless, for the decode and the factored path, a still
// and a moving camera, optionally with every tensor cut to K terms (the factored path's cost grows with
// K, the warm decode path's does not). A benchmark, not a test: it times.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "format/model_format.h"

namespace btfx::engine {
class Device;
}

namespace btfx::bench {

struct RenderBenchOptions {
  int width = 1280, height = 720;
  int frames = 20;            // timed frames per row (the median is reported)
  int warmup = 3;             // untimed frames before each row
  double degreesPerFrame = 2; // camera orbit per frame for the moving rows
  double azimuth = 15;        // camera azimuth (degrees, object frame) of the first frame
  double elevation = 20;      // camera elevation (degrees)
  std::vector<size_t> terms;  // also time the model cut to each of these term counts
  std::vector<std::string> paths{"decode", "factored"}; // render paths to time (engine::renderPathName)
  std::vector<std::string> cameras{"still", "moving"};  // cameras to time
  bool prefetch = true;       // decode path: decode ahead of the camera (engine/render/decode_prefetch.h)
};

struct RenderBenchRow {
  std::string path, camera; // decode or factored; still or moving
  double terms = 0;         // mean terms per channel tensor of the model timed
  double medianMs = 0, p90Ms = 0, p99Ms = 0, worstMs = 0;
  double planMs = 0, gpuMs = 0; // medians: CPU planning and recording; submission to completion
  // Medians of the GPU's own timestamps (0 where the device has none): the decode's dispatches (paths
  // that decode) and the draw.
  double decodeGpuMs = 0, drawGpuMs = 0;
  double texturesUsed = 0;      // median per frame
  double texturesDecoded = 0;   // mean per frame: decodes come in bursts
  double texturesAhead = 0;     // mean per frame: of those, decoded ahead of the camera (decode_prefetch.h)
  double workingMiB = 0;        // GPU memory the path keeps for decoded data
  double gpuMiB = 0;            // device-local memory the path holds: the model's factors and the working set
  // The row's first frame, with an empty cache: every texture it uses is decoded (the first frame of a
  // viewer, and the worst case of a lattice-cell crossing): ms from planning to completion, textures.
  double coldMs = 0, coldDecoded = 0;
};

struct RenderBenchResult {
  std::vector<RenderBenchRow> rows;
  std::string deviceName;
  double allTexturesMiB = 0; // what decoding every texture of the model would take
};

// The model as stored, then cut to each of options.terms, each timed on every path of options.paths with
// a still and then a moving camera orbiting its bounding sphere. `onRow` (may be empty) sees each row as
// it is measured.
RenderBenchResult runRenderBench(const engine::Device& device, const format::Model& model, const RenderBenchOptions& options,
                                 const std::function<void(const RenderBenchRow&)>& onRow = {});
// The same for a model file: the model as stored is drawn from the file as its frames read it, so the first
// row's cold first frame includes reading what it draws, as a viewer's does; then the whole file is read,
// and the other rows (and the cut models, read whole) time frame rates, not loading.
RenderBenchResult runRenderBench(const engine::Device& device, const std::filesystem::path& model, const RenderBenchOptions& options,
                                 const std::function<void(const RenderBenchRow&)>& onRow = {});

// The model with every channel tensor cut to its first `terms` terms (the greedy expansion's terms come
// in decreasing order, so this is the model a looser stopping rule would give).
format::Model truncatedModel(const format::Model& model, size_t terms);

// One line per row; the closing line that names the model (`modelName`), the frame size and the device;
// the rows as CSV.
std::string formatRenderBenchRow(const RenderBenchRow& row);
std::string formatRenderBenchSummary(const std::string& modelName, const format::Model& model, const RenderBenchOptions& options,
                                     const RenderBenchResult& result);
std::string formatRenderBenchCsv(const std::vector<RenderBenchRow>& rows);

} // namespace btfx::bench
