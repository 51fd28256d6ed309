#pragma once
// `mpirun -np N btfx compress ...`: compression of one raw database across MPI ranks (OpenMPI from
// Debian). Every rank opens the database itself (on a cluster: a shared file system) and compresses
// the polygons i with i % N == rank, with its share of the node's cores; the ranks send their share to
// rank 0 as model bytes (format/'s checked encoder and decoder), and rank 0 merges them in polygon
// order and alone writes the model. A polygon's compression depends only on its own textures, so the
// model is byte-identical to a single-process run, whatever N.
//
// Without mpirun (no launcher environment), nothing here initialises MPI and compression runs as one
// process: the command behaves exactly as without MPI.
#include <functional>
#include <optional>

#include "compress/polygon_compressor.h"

namespace btfx::cluster {

// Whether this process was started by an MPI launcher (OpenMPI's or a PMI one's environment).
bool launchedByMpi();

// MPI for the lifetime of the object: MPI_Init_thread (funnelled: only the calling thread talks to
// MPI; the compression threads do not) and MPI_Finalize.
class MpiSession {
public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ranks on this node (OMPI_COMM_WORLD_LOCAL_SIZE, else 1): a rank's default thread count is the
  // node's cores divided by it.
  int localSize() const { return localSize_; }

private:
  int rank_ = 0, size_ = 1, localSize_ = 1;
};

// Compresses db across the session's ranks. Rank 0 gets the whole model (and every polygon's CPU time
// in `timings`); other ranks get nullopt. A rank that fails prints its error and ends every rank with
// MPI_Abort and the error's exit code, so no rank waits forever and rank 0 writes nothing.
std::optional<compress::Model> compressAcrossRanks(const MpiSession& mpi, compress::DatabaseReader& db,
                                                   const compress::CompressOptions& options,
                                                   const std::function<void()>& onPolygon = {},
                                                   compress::CompressTimings* timings = nullptr);

} // namespace btfx::cluster
