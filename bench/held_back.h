#pragma once
// Held-back conditions (`btfx bench report`): a copy of a capture set with some of its slots listed as
// missing, so that the database and the model made from it never saw them, and renders at those slots
// measure interpolation, not memorisation, against their photographs and the platform's truth.
#include <array>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace btfx::bench {

struct HeldBackCapture {
  std::filesystem::path capture;             // the copy: rig.json and links to the original's files
  std::vector<std::array<int, 4>> slots;     // held back, [a, b, g, d] (capture/FORMAT.md)
  std::set<std::string> views;               // the truth lattice views at those slots
};

// The image file of a slot in a capture set: images/aAA_bBB_gGG_dDD.png (or .exr where that is there).
std::filesystem::path slotImage(const std::filesystem::path& capture, const std::array<int, 4>& slot);

// Writes `out` (replacing it): capture's rig.json with `slots` added to "missing", and symbolic links to
// every other file of the capture, leaving the held-back slots' images out. A slot already missing, out of
// the rig, or listed twice is an input error naming rig.json.
HeldBackCapture holdBack(const std::filesystem::path& capture, const std::vector<std::array<int, 4>>& slots,
                         const std::filesystem::path& out);

} // namespace btfx::bench
