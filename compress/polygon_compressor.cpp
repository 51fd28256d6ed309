#include "compress/polygon_compressor.h"

#include <chrono>
#include <mutex>

#include "compress/parallel.h"

namespace btfx::compress {

ChannelOptions paperChannelOptions(Method method) {
  ChannelOptions o;
  o.method = method;
  o.separateDc = method != Method::Svd;
  return o;
}

std::vector<ModelChannel> compressPolygon(const PolygonTextures& p, const ChannelOptions& options,
                                          const std::string& where) {
  std::vector<ModelChannel> out;
  for (size_t c = 0; c < p.channels; ++c) {
    const auto start = std::chrono::steady_clock::now();
    const std::string label = where + " channel " + std::to_string(c);
    ChannelResult r = compressChannel(p.grid, p.channel(c), options, label.c_str());
    ModelChannel m;
    m.method = r.method;
    m.dc = std::move(r.dc);
    m.terms = std::move(r.terms);
    m.powerIterations = uint32_t(r.stats.powerIterations);
    m.residualSquared = r.stats.residualSquared;
    m.targetSquared = r.stats.targetSquared;
    m.seconds = std::chrono::duration<float>(std::chrono::steady_clock::now() - start).count();
    out.push_back(std::move(m));
  }
  return out;
}

Model compressDatabase(DatabaseReader& db, const CompressOptions& options, const std::function<void()>& onPolygon) {
  const DatabaseInfo& info = db.info();
  Model model;
  model.grid = info.grid;
  model.channels = info.channels;
  std::copy(std::begin(info.stepDegrees), std::end(info.stepDegrees), model.stepDegrees);
  model.mesh = info.mesh;
  model.tensors.resize(info.polygonCount() * info.channels);
  std::mutex readMutex; // one file stream; reading is a small share of the work
  parallelFor(info.polygonCount(), options.threads, [&](size_t i) {
    PolygonTextures p = [&] {
      std::lock_guard lock(readMutex);
      return db.read(i).take();
    }();
    std::vector<ModelChannel> channels = compressPolygon(p, options.channel, "polygon " + std::to_string(i));
    for (size_t c = 0; c < channels.size(); ++c) model.tensors[i * info.channels + c] = std::move(channels[c]);
    if (onPolygon) onPolygon();
  });
  return model;
}

std::vector<double> decodeModelChannel(const Grid& grid, const ModelChannel& channel) {
  ChannelResult r;
  r.method = channel.method;
  r.dims = packedDims(channel.method, grid);
  r.dc = channel.dc;
  r.terms = channel.terms;
  return decodeChannel(grid, r);
}

} // namespace btfx::compress
