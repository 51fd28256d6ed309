#include "cluster/mpi_compress.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "base/error.h"
#include "format/model_format.h"

namespace btfx::cluster {
namespace {

constexpr int kTagModel = 1, kTagTimes = 2;
constexpr size_t kChunkBytes = size_t(1) << 30; // MPI counts are ints: a large share goes in pieces

int environmentInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return *end == '\0' && n > 0 && n < (1 << 24) ? int(n) : fallback;
}

void sendBytes(const std::vector<std::byte>& bytes, int to) {
  const uint64_t n = bytes.size();
  MPI_Send(&n, 1, MPI_UINT64_T, to, kTagModel, MPI_COMM_WORLD);
  for (size_t offset = 0; offset < n; offset += kChunkBytes)
    MPI_Send(bytes.data() + offset, int(std::min<size_t>(kChunkBytes, n - offset)), MPI_BYTE, to, kTagModel,
             MPI_COMM_WORLD);
}

std::vector<std::byte> receiveBytes(int from) {
  uint64_t n = 0;
  MPI_Recv(&n, 1, MPI_UINT64_T, from, kTagModel, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  std::vector<std::byte> bytes(n);
  for (size_t offset = 0; offset < n; offset += kChunkBytes)
    MPI_Recv(bytes.data() + offset, int(std::min<size_t>(kChunkBytes, n - offset)), MPI_BYTE, from, kTagModel,
             MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

[[noreturn]] void abortAll(int rank, const std::string& what, int code) {
  std::fprintf(stderr, "btfx: rank %d: %s\n", rank, what.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code); // MPI_Abort does not return; this keeps the compiler and a broken launcher honest
}

// Copies polygon k of `part` into polygon i of `full` (channels, presence, alpha).
void placePolygon(const compress::Model& part, size_t k, compress::Model& full, size_t i) {
  const size_t c = full.channels, words = full.presenceWords();
  for (size_t ch = 0; ch < c; ++ch) full.tensors[i * c + ch] = part.tensors[k * c + ch];
  if (part.presence.empty()) { // every texture of the part present
    const std::vector<uint8_t> all(full.grid.textures(), 1);
    const std::vector<uint32_t> bits = format::presenceBits(all);
    std::copy(bits.begin(), bits.end(), full.presence.begin() + std::ptrdiff_t(i * words));
  } else {
    const std::span<const uint32_t> bits = part.presenceOf(k);
    std::copy(bits.begin(), bits.end(), full.presence.begin() + std::ptrdiff_t(i * words));
  }
  if (full.hasAlpha()) full.alpha[i] = part.alpha.empty() ? std::nullopt : part.alpha[k];
}

} // namespace

bool launchedByMpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  localSize_ = environmentInt("OMPI_COMM_WORLD_LOCAL_SIZE", 1);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

std::optional<compress::Model> compressAcrossRanks(const MpiSession& mpi, compress::DatabaseReader& db,
                                                   const compress::CompressOptions& options,
                                                   const std::function<void()>& onPolygon,
                                                   compress::CompressTimings* timings) {
  const auto wallStart = std::chrono::steady_clock::now();
  const size_t P = db.info().polygonCount(), ranks = size_t(mpi.size()), rank = size_t(mpi.rank());
  std::vector<size_t> mine;
  for (size_t i = rank; i < P; i += ranks) mine.push_back(i);
  compress::CompressOptions o = options;
  if (o.threads == 0)
    o.threads = std::max<size_t>(1, std::max(1u, std::thread::hardware_concurrency()) / size_t(mpi.localSize()));

  compress::Model part;
  compress::CompressTimings partTimes;
  std::vector<std::byte> bytes;
  try {
    part = compress::compressPolygons(db, o, mine, onPolygon, &partTimes);
    if (rank != 0) bytes = format::encodeModel(part);
  } catch (const Failure& f) {
    abortAll(mpi.rank(), f.what(), f.error().exitCode());
  } catch (const std::exception& e) {
    abortAll(mpi.rank(), e.what(), 1);
  }
  if (rank != 0) {
    sendBytes(bytes, 0);
    MPI_Send(partTimes.polygonCpuSeconds.data(), int(partTimes.polygonCpuSeconds.size()), MPI_DOUBLE, 0, kTagTimes,
             MPI_COMM_WORLD);
    return std::nullopt;
  }

  compress::Model full = part; // the header fields; the mesh and per-polygon arrays are set below
  full.mesh = db.info().mesh;
  full.tensors.assign(P * full.channels, {});
  full.presence.assign(P * full.presenceWords(), 0);
  if (db.info().hasAlpha) full.alpha.assign(P, std::nullopt);
  std::vector<double> cpu(P, 0.0);
  for (size_t k = 0; k < mine.size(); ++k) {
    placePolygon(part, k, full, mine[k]);
    cpu[mine[k]] = partTimes.polygonCpuSeconds[k];
  }
  for (size_t r = 1; r < ranks; ++r) {
    const std::vector<std::byte> received = receiveBytes(int(r));
    Result<compress::Model> decoded = format::decodeModel(received, "rank " + std::to_string(r) + "'s share");
    if (!decoded) abortAll(0, decoded.error().describe(), 1);
    const compress::Model& share = decoded.value();
    const size_t count = share.polygonCount();
    if (count != (P - r + ranks - 1) / ranks) abortAll(0, "rank " + std::to_string(r) + " sent a share of the wrong size", 1);
    std::vector<double> times(count);
    MPI_Recv(times.data(), int(count), MPI_DOUBLE, int(r), kTagTimes, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    for (size_t k = 0; k < count; ++k) {
      placePolygon(share, k, full, r + k * ranks);
      cpu[r + k * ranks] = times[k];
    }
  }
  if (timings) {
    timings->polygonCpuSeconds = std::move(cpu);
    timings->wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  }
  return full;
}

} // namespace btfx::cluster
