#pragma once
// Writes a btfx-capture set (capture/FORMAT.md) into a staging folder and renames it into place when
// every image is written, so that a reader never sees a partial capture.
#include <atomic>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "capture/format/rig.h"
#include "capture/format/staging_folder.h"

namespace btfx::capture {

class CaptureWriter {
public:
  // Validates rig (lattice, missing list) and opens the staging folder beside dir; an existing dir is
  // replaced at commit only if it is empty or holds a rig.json. Throws Failure on a bad rig or I/O error.
  CaptureWriter(std::filesystem::path dir, Rig rig);

  // Writes camera b's background image. image: CV_8UC3 or CV_16UC3 (OpenCV BGR order), rig size.
  void writeBackground(int b, const cv::Mat& image);
  // Writes one slot's image (PNG; same types as above). Thread-safe for distinct slots. A slot listed
  // missing, a slot out of range or an image of the wrong size is a Failure(Runtime): a caller's bug.
  void writeImage(const Slot& slot, const cv::Mat& image);
  // Writes an extra file of the capture set (scan.ply) given its bytes, relative to the folder.
  void writeFile(const std::filesystem::path& relative, std::span<const std::byte> bytes);

  // Writes rig.json and renames the folder into place. Throws Failure(Runtime) if an image or a
  // background is still unwritten.
  void commit();

  const Rig& rig() const { return rig_; }
  const std::filesystem::path& stagingPath() const { return staging_.path(); }

private:
  void writePng(const std::filesystem::path& relative, const cv::Mat& image);

  Rig rig_;
  StagingFolder staging_;
  std::unique_ptr<std::atomic<bool>[]> written_;
  std::vector<char> backgroundWritten_;
};

} // namespace btfx::capture
