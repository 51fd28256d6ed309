#include "bench/held_back.h"

#include <nlohmann/json.hpp>

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/json.h"
#include "capture/format/rig.h"

namespace btfx::bench {
namespace fs = std::filesystem;

namespace {

std::string slotStem(const std::array<int, 4>& s) {
  return fs::path(capture::slotFileName(capture::Slot{s[0], s[1], s[2], s[3]})).stem().string();
}

} // namespace

fs::path slotImage(const fs::path& capture, const std::array<int, 4>& slot) {
  const capture::Slot s{slot[0], slot[1], slot[2], slot[3]};
  const fs::path png = capture / capture::slotFileName(s, "png"), exr = capture / capture::slotFileName(s, "exr");
  return fs::exists(exr) && !fs::exists(png) ? exr : png;
}

HeldBackCapture holdBack(const fs::path& capture, const std::vector<std::array<int, 4>>& slots, const fs::path& out) {
  const fs::path rigPath = capture / "rig.json";
  nlohmann::json rig = readJsonFile(rigPath);
  const JsonField root(rig, rigPath.string());
  const int counts[4] = {int(root["turntable"]["count"].integer(1, 360)), int(root["cameras"].size()),
                         int(root["lamp_circle"]["count"].integer(1, 360)), int(root["lamps"].size())};
  std::set<std::array<int, 4>> missing;
  for (size_t i = 0; i < root["missing"].size(); ++i) {
    const JsonField m = root["missing"][i];
    missing.insert({int(m[0].integer(0, 1 << 16)), int(m[1].integer(0, 1 << 16)), int(m[2].integer(0, 1 << 16)),
                    int(m[3].integer(0, 1 << 16))});
  }
  HeldBackCapture held;
  std::set<std::string> leftOut;
  for (const std::array<int, 4>& s : slots) {
    for (int k = 0; k < 4; ++k)
      if (s[size_t(k)] < 0 || s[size_t(k)] >= counts[k])
        throw Failure(inputError(rigPath.string(), "missing", "held-back slot " + slotStem(s) + " is outside the rig"));
    if (!missing.insert(s).second)
      throw Failure(inputError(rigPath.string(), "missing", "held-back slot " + slotStem(s) + " is missing already or listed twice"));
    rig["missing"].push_back({s[0], s[1], s[2], s[3]});
    held.slots.push_back(s);
    leftOut.insert(slotStem(s));
  }

  fs::remove_all(out);
  fs::create_directories(out / "images");
  for (const fs::directory_entry& e : fs::directory_iterator(capture)) {
    const std::string name = e.path().filename().string();
    if (name == "rig.json" || name == "images") continue;
    fs::create_symlink(fs::absolute(e.path()), out / name);
  }
  for (const fs::directory_entry& e : fs::directory_iterator(capture / "images"))
    if (!leftOut.count(e.path().stem().string())) fs::create_symlink(fs::absolute(e.path()), out / "images" / e.path().filename());
  const std::string text = rig.dump(1) + "\n";
  writeTextAtomic(out / "rig.json", text);
  held.capture = out;
  return held;
}

} // namespace btfx::bench
