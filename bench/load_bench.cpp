#include "bench/load_bench.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>

#include "acquire/stage_meter.h"
#include "bench/orbit.h"
#include "engine/render/database_source.h"
#include "engine/render/texture_source.h"
#include "engine/vk/device.h"
#include "engine/vk/render_target.h"
#include "format/model_file.h"

namespace btfx::bench {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

bool isDatabase(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[8] = {};
  if (!in.read(magic, 8)) throw Failure(inputError(file.string(), {}, "cannot read"));
  if (std::memcmp(magic, "BTFXRAW", 8) == 0) return true;
  if (std::memcmp(magic, "BTFXMDL", 8) == 0) return false;
  throw Failure(inputError(file.string(), "magic", "neither a btfx model nor a raw database"));
}

} // namespace

LoadBenchResult runLoadBench(const std::filesystem::path& file, const LoadBenchOptions& o) {
  LoadBenchResult r;
  const auto start = Clock::now();
  const bool database = isDatabase(file);
  r.kind = database ? "database" : "model";
  r.fileBytes = std::filesystem::file_size(file);
  engine::DeviceOptions deviceOptions;
  deviceOptions.validation = o.validate;
  auto device = engine::Device::create(deviceOptions).take();
  r.device = device->name();
  r.deviceMs = msSince(start);

  auto t = Clock::now();
  std::unique_ptr<engine::TextureSource> source;
  engine::DatabaseTextureSource* db = nullptr;
  engine::ModelTextureSource* model = nullptr;
  if (database) {
    auto s = std::make_unique<engine::DatabaseTextureSource>(file);
    db = s.get();
    source = std::move(s);
  } else {
    auto s = std::make_unique<engine::ModelTextureSource>(*device, format::ModelFile::open(file).take());
    model = s.get();
    source = std::move(s);
  }
  r.openMs = msSince(t);
  r.polygons = source->mesh().triangleCount();

  t = Clock::now();
  const Orbit orbit(source->mesh());
  engine::BtfModelPass pass(*device, *source, o.path, engine::cacheSlotsFor(*source, false));
  engine::RenderTarget target(*device, uint32_t(o.width), uint32_t(o.height));
  engine::FrameContext frames(*device, 1);
  r.passMs = msSince(t);

  for (int f = 0; f < o.frames; ++f) {
    t = Clock::now();
    const engine::BtfView view = orbit.view(o.azimuth + o.degreesPerFrame * f, o.elevation, o.width, o.height);
    const engine::ViewFrame frame(*source, view);
    engine::Frame& fr = frames.begin();
    pass.prepare(fr, frame.conditions);
    target.begin(fr.cmd(), view.background);
    pass.draw(fr, frame.objectToClip);
    target.end(fr.cmd());
    const engine::Readback image = target.recordReadback(fr);
    frames.submit();
    frames.wait();
    (void)image.image();
    r.frameMs.push_back(msSince(t));
    r.polygonsRead.push_back(db ? db->recordsRead() : model->gpuModel()->residentPolygons());
  }
  r.bytesRead = db ? db->bytesRead() : model->file()->bytesRead();
  r.totalMs = msSince(start);
  r.rssMiB = acquire::StageMeter::processResidentMiB();
  r.peakRssMiB = acquire::StageMeter::processPeakMiB();
  device->throwOnValidationMessages();
  return r;
}

std::string formatLoadBench(const std::string& name, const LoadBenchResult& r) {
  char line[512];
  std::string out;
  std::snprintf(line, sizeof line, "%s %s (%.1f MiB, %zu polygons) on %s:\n", r.kind.c_str(), name.c_str(),
                double(r.fileBytes) / (1 << 20), r.polygons, r.device.c_str());
  out += line;
  std::snprintf(line, sizeof line, "  device %.0f ms, open %.0f ms, passes %.0f ms\n", r.deviceMs, r.openMs, r.passMs);
  out += line;
  for (size_t f = 0; f < r.frameMs.size(); ++f) {
    std::snprintf(line, sizeof line, "  frame %zu: %.0f ms, %zu polygons read so far\n", f, r.frameMs[f], r.polygonsRead[f]);
    out += line;
  }
  std::snprintf(line, sizeof line,
                "  first frame %.0f ms after start, all %.0f ms; read %.1f MiB of the file (%.1f%%); resident %.0f MiB, peak %.0f MiB\n",
                r.deviceMs + r.openMs + r.passMs + (r.frameMs.empty() ? 0 : r.frameMs[0]), r.totalMs,
                double(r.bytesRead) / (1 << 20), 100.0 * double(r.bytesRead) / double(std::max<uint64_t>(1, r.fileBytes)), r.rssMiB,
                r.peakRssMiB);
  out += line;
  return out;
}

} // namespace btfx::bench
