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

size_t storedBytes(const ModelChannel& c) {
  size_t dims = 0;
  for (size_t d : c.terms.dims) dims += d;
  return c.terms.terms() * (2 * dims + 4 * (c.terms.dims.size() + 1)) + 2 * c.dc.q.size() + (c.dc.q.empty() ? 0 : 4);
}

std::vector<ModelChannel> compressPolygonBest(const PolygonTextures& p, const ChannelOptions& options,
                                              const std::string& where) {
  std::vector<ModelChannel> best;
  for (Method m : {Method::Svd, Method::Tpe3, Method::Tpe4}) {
    ChannelOptions o = options;
    o.method = m;
    o.separateDc = m != Method::Svd;
    std::vector<ModelChannel> got = compressPolygon(p, o, where);
    if (best.empty()) {
      best = std::move(got);
      continue;
    }
    for (size_t c = 0; c < got.size(); ++c) {
      const bool met = got[c].residualSquared <= got[c].targetSquared;
      const bool bestMet = best[c].residualSquared <= best[c].targetSquared;
      const float seconds = best[c].seconds + got[c].seconds;
      if ((met && !bestMet) || (met == bestMet && storedBytes(got[c]) < storedBytes(best[c]))) best[c] = std::move(got[c]);
      best[c].seconds = seconds; // the choice costs all three
    }
  }
  return best;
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
    const std::string where = "polygon " + std::to_string(i);
    std::vector<ModelChannel> channels =
        options.best ? compressPolygonBest(p, options.channel, where) : compressPolygon(p, options.channel, where);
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
