#include "capture/format/capture_writer.h"

#include <opencv2/imgcodecs.hpp>

#include "capture/format/rig_json.h"
#include "base/atomic_file.h"

namespace btfx::capture {
namespace fs = std::filesystem;

CaptureWriter::CaptureWriter(fs::path dir, Rig rig)
    : rig_(rigFromJson(rigToJson(rig), "(rig being written)")), // the reader's checks, applied before any work
      staging_(std::move(dir), "rig.json"), written_(new std::atomic<bool>[rig_.slotCount()]),
      backgroundWritten_(rig_.cameras.size(), 0) {
  for (size_t i = 0; i < rig_.slotCount(); ++i) written_[i] = false;
  fs::create_directory(staging_.path() / "images");
  fs::create_directory(staging_.path() / "background");
}

void CaptureWriter::writePng(const fs::path& relative, const cv::Mat& image) {
  if (image.cols != rig_.width || image.rows != rig_.height || (image.type() != CV_8UC3 && image.type() != CV_16UC3))
    throw Failure(runtimeError("CaptureWriter: " + relative.string() + " must be a " + std::to_string(rig_.width) +
                               "x" + std::to_string(rig_.height) + " 3-channel 8- or 16-bit image"));
  const fs::path target = staging_.path() / relative;
  fs::create_directories(target.parent_path());
  // Level 1: noisy photographs hardly compress further, and level 1 is several times faster.
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, 1};
  writeViaTemporary(target, [&](const fs::path& temp) {
    bool ok = false;
    try {
      ok = cv::imwrite(temp.string(), image, params);
    } catch (const cv::Exception& e) {
      throw Failure(Error{ErrorKind::Runtime, temp.string(), {}, std::string("cannot write the image: ") + e.what()});
    }
    if (!ok) throw Failure(Error{ErrorKind::Runtime, temp.string(), {}, "cannot write the image"});
  });
}

void CaptureWriter::writeBackground(int b, const cv::Mat& image) {
  if (b < 0 || b >= int(rig_.cameras.size())) throw Failure(runtimeError("CaptureWriter: no camera " + std::to_string(b)));
  writePng(rig_.cameras[size_t(b)].background, image);
  backgroundWritten_[size_t(b)] = 1;
}

void CaptureWriter::writeImage(const Slot& s, const cv::Mat& image) {
  if (s.a < 0 || s.a >= rig_.turntableCount || s.b < 0 || s.b >= int(rig_.cameras.size()) || s.g < 0 ||
      s.g >= rig_.lampCircleCount || s.d < 0 || s.d >= int(rig_.lamps.size()))
    throw Failure(runtimeError("CaptureWriter: slot out of range"));
  if (rig_.isMissing(s)) throw Failure(runtimeError("CaptureWriter: " + slotFileName(s) + " is listed missing"));
  writePng(slotFileName(s), image);
  written_[slotIndex(rig_, s)] = true;
}

void CaptureWriter::writeFile(const fs::path& relative, std::span<const std::byte> bytes) {
  const fs::path target = staging_.path() / relative;
  fs::create_directories(target.parent_path());
  writeFileAtomic(target, bytes);
}

void CaptureWriter::commit() {
  for (size_t b = 0; b < backgroundWritten_.size(); ++b)
    if (!backgroundWritten_[b]) throw Failure(runtimeError("CaptureWriter: background of camera " + std::to_string(b) + " not written"));
  for (const Slot& s : rig_.allSlots())
    if (!rig_.isMissing(s) && !written_[slotIndex(rig_, s)])
      throw Failure(runtimeError("CaptureWriter: " + slotFileName(s) + " not written"));
  const std::string text = rigToJson(rig_).dump(1) + "\n";
  writeTextAtomic(staging_.path() / "rig.json", text);
  staging_.commit();
}

} // namespace btfx::capture
