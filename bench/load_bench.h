#pragma once
// `btfx bench load`: what a user waits for before the first frame of a compressed model or a raw database
// (`btfx render` of one frame, in one process): the device, opening the file, the passes (shader
// compilation), then each frame (the first one reads what it draws), with what was read of the file
// and the process's memory. A benchmark, not a test.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/render/btf_model_pass.h"

namespace btfx::bench {

struct LoadBenchOptions {
  int width = 384, height = 384;
  double azimuth = 15, elevation = 20; // the first frame's camera (bench/orbit.h)
  int frames = 3;                      // frames drawn, the camera orbiting between them
  double degreesPerFrame = 10;
  engine::RenderPath path = engine::RenderPath::Decode;
  bool validate = false;
};

struct LoadBenchResult {
  std::string kind; // "model" or "database"
  std::string device;
  double deviceMs = 0, openMs = 0, passMs = 0, totalMs = 0;
  std::vector<double> frameMs;       // each frame: plan, read, decode, draw and read back
  std::vector<size_t> polygonsRead;  // after each frame: polygons read from the file so far
  size_t polygons = 0;
  uint64_t fileBytes = 0, bytesRead = 0; // bytes of the file read by the end
  double rssMiB = 0, peakRssMiB = 0;     // the process's resident memory at the end, and its peak
};

// Failure(Input) naming the file if it is neither a model nor a database, or is malformed.
LoadBenchResult runLoadBench(const std::filesystem::path& file, const LoadBenchOptions& options);
std::string formatLoadBench(const std::string& name, const LoadBenchResult& result);

} // namespace btfx::bench
