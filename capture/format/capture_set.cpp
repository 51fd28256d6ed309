#include "capture/format/capture_set.h"

#include <cassert>
#include <cmath>
#include <cstdio>
#include <set>

#include <opencv2/imgcodecs.hpp>

#include "image/image_header.h"
#include "capture/format/rig_json.h"
#include "base/json.h"
#include "image/linear_image.h"

namespace btfx::capture {
namespace fs = std::filesystem;
namespace {

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

Result<Ok> checkSize(const fs::path& path, const Rig& rig) {
  Result<image::ImageHeader> h = image::readImageHeader(path);
  if (!h) return h.error();
  if (h.value().width != rig.width || h.value().height != rig.height)
    return inputError(path.string(), {}, "image is " + sizeText(h.value().width, h.value().height) +
                                             ", rig.json image_size is " + sizeText(rig.width, rig.height));
  return Ok{};
}

// Parses "aAA_bBB_gGG_dDD.ext"; false for any other name.
bool parseSlotName(const std::string& name, Slot& s, std::string& ext) {
  int a, b, g, d, n = 0;
  if (name.size() < 16 || std::sscanf(name.c_str(), "a%2d_b%2d_g%2d_d%2d.%n", &a, &b, &g, &d, &n) != 4 || n != 16)
    return false;
  s = {a, b, g, d};
  ext = name.substr(16);
  // Exactly two digits per index: the canonical name must reproduce the file name.
  return a >= 0 && b >= 0 && g >= 0 && d >= 0 && slotFileName(s, ext) == "images/" + name;
}

} // namespace

const fs::path& CaptureSet::image(const Slot& s) const { return images[slotIndex(rig, s)]; }

Result<CaptureSet> readCaptureSet(const fs::path& dir, bool checkImageHeaders) {
  try {
    CaptureSet set;
    set.dir = dir;
    const fs::path rigPath = dir / "rig.json";
    if (!fs::is_directory(dir)) return inputError(dir.string(), {}, "not a folder");
    const nlohmann::json rigDocument = readJsonFile(rigPath);
    set.rig = rigFromJson(rigDocument, rigPath.string());
    for (const std::string& field : unknownRigFields(rigDocument))
      set.warnings.push_back(rigPath.string() + ": " + field + ": unknown field, ignored");
    set.lattice = validateRigLattice(set.rig, rigPath.string());
    const Rig& rig = set.rig;

    for (size_t b = 0; b < rig.cameras.size(); ++b) {
      const fs::path bg = dir / rig.cameras[b].background;
      if (!fs::is_regular_file(bg))
        return inputError(rigPath.string(), "cameras[" + std::to_string(b) + "].background",
                          "the file " + bg.string() + " does not exist");
      if (Result<Ok> r = checkSize(bg, rig); !r) return r.error();
    }

    // One directory listing, then every slot is looked up in it.
    std::set<std::string> present;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir / "images", ec)) {
      Slot s;
      std::string ext;
      const std::string name = e.path().filename().string();
      if (!parseSlotName(name, s, ext)) continue; // not an image of the set (a note, a thumbnail)
      if (ext != "png" && ext != "exr")
        return inputError(e.path().string(), {}, "capture images must be .png or .exr");
      if (s.a >= rig.turntableCount || s.b >= int(rig.cameras.size()) || s.g >= rig.lampCircleCount ||
          s.d >= int(rig.lamps.size()))
        return inputError(e.path().string(), {}, "slot index beyond the counts in rig.json");
      present.insert(name);
    }

    set.images.resize(rig.slotCount());
    for (const Slot& s : rig.allSlots()) {
      const std::string png = slotFileName(s, "png").substr(7), exr = slotFileName(s, "exr").substr(7);
      const bool hasPng = present.count(png) > 0, hasExr = present.count(exr) > 0;
      const fs::path path = dir / "images" / (hasExr ? exr : png);
      if (hasPng && hasExr) return inputError(path.string(), {}, "both a .png and an .exr image for one slot");
      const bool listed = rig.isMissing(s);
      if (!hasPng && !hasExr && !listed)
        return inputError(path.string(), {}, "image is neither present nor listed in rig.json \"missing\"");
      if ((hasPng || hasExr) && listed)
        return inputError(path.string(), {}, "image is present but rig.json lists it in \"missing\"");
      if (listed) continue;
      if (checkImageHeaders)
        if (Result<Ok> r = checkSize(path, rig); !r) return r.error();
      set.images[slotIndex(rig, s)] = path;
    }
    if (fs::is_regular_file(dir / "scan.ply")) set.scan = dir / "scan.ply";
    return set;
  } catch (const Failure& f) {
    return f.error();
  }
}

Result<cv::Mat> loadCaptureImage(const CaptureSet& set, const Slot& slot) {
  assert(!set.image(slot).empty());
  return image::readLinear(set.image(slot), set.rig.width, set.rig.height);
}

Result<cv::Mat> loadBackgroundImage(const CaptureSet& set, int b) {
  return image::readLinear(set.dir / set.rig.cameras[size_t(b)].background, set.rig.width, set.rig.height);
}

} // namespace btfx::capture
