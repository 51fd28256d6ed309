#pragma once
// Re-indexing (paper section 3): a capture slot (turntable a, camera b, lamp circle g, lamp d) becomes the
// database texture (i_vtheta, i_vphi, i_ltheta, i_lphi) of capture/FORMAT.md "The angular lattice and the
// database indices", stored at format::Grid's texture index ((vt Nvp + vp) Nlt + lt) Nlp + lp.
#include <cstddef>

#include "capture/format/capture_set.h"
#include "format/btf_database.h"

namespace btfx::acquire {

// The database grid of a validated capture set: N_vtheta = N_ltheta = turntable count, N_vphi = cameras,
// N_lphi = lamps, with texelsPerEdge (n) giving Nt = n(n+1)/2.
format::Grid databaseGrid(const capture::CaptureSet& set, size_t texelsPerEdge);

// Sampling intervals in degrees (view theta, view phi, light theta, light phi); a single camera or lamp
// has no elevation step and gets the azimuth step (any positive value means nothing for one sample).
// Elevations that decrease with the camera (lamp) index are an input Error naming rig.json: the
// database's intervals are positive.
void samplingSteps(const capture::CaptureSet& set, float out[4]);

// The texture index of one slot on grid.
size_t textureIndex(const format::Grid& grid, const capture::LatticeIndex& i);
size_t slotTexture(const capture::CaptureSet& set, const format::Grid& grid, const capture::Slot& s);

// The object-frame view and light directions of a lattice point (inverse of the re-indexing).
Eigen::Vector3d latticeViewDirection(const capture::Lattice& lattice, const capture::LatticeIndex& i);
Eigen::Vector3d latticeLightDirection(const capture::Lattice& lattice, const capture::LatticeIndex& i);

} // namespace btfx::acquire
