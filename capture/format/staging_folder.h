#pragma once
// A folder written in full under a temporary name beside its target and renamed into place at the end, so
// that a reader never sees half a capture set: after a failure or an interrupt the target is untouched.
#include <filesystem>
#include <optional>
#include <string>

#include "base/temporary.h"

namespace btfx::capture {

class StagingFolder {
public:
  // Creates "<target>.tmp-<pid>-<n>" beside target (a base/temporary.h Temporary: removed on an
  // exception or interrupt, or by the next run if this one is killed). marker is the file whose presence makes an existing
  // target ours to replace (rig.json, truth.json); an existing target that is neither empty nor has the
  // marker is left alone and the constructor throws Failure(Input). Throws Failure(Runtime) on I/O errors.
  StagingFolder(std::filesystem::path target, std::string marker);
  ~StagingFolder() = default; // the Temporary removes the folder unless committed
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  const std::filesystem::path& path() const { return staging_.path(); }
  const std::filesystem::path& target() const { return target_; }
  // Replaces target (if any) by the staging folder. Throws Failure(Runtime) if a rename fails.
  void commit();

private:
  std::filesystem::path target_;
  std::string marker_;
  Temporary staging_;
};

} // namespace btfx::capture
