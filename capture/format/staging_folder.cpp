#include "capture/format/staging_folder.h"

#include "base/error.h"

namespace btfx::capture {
namespace fs = std::filesystem;
namespace {

void checkReplaceable(const fs::path& target, const std::string& marker) {
  std::error_code ec;
  if (!fs::exists(target, ec)) return;
  if (!fs::is_directory(target, ec))
    throw Failure(inputError(target.string(), {}, "exists and is not a folder; remove it or choose another output"));
  if (fs::is_empty(target, ec) || fs::exists(target / marker, ec)) return;
  throw Failure(inputError(target.string(), {}, "exists and has no " + marker +
                                                    "; it is not btfx output, so it is left alone (remove it or "
                                                    "choose another output)"));
}

// "out/cap/" names "out/cap"; the target is checked and its parent made before the temporary is named.
fs::path preparedTarget(fs::path target, const std::string& marker) {
  if (target.filename().empty()) target = target.parent_path();
  checkReplaceable(target, marker);
  std::error_code ignored;
  if (!target.parent_path().empty()) fs::create_directories(target.parent_path(), ignored);
  return target;
}

} // namespace

StagingFolder::StagingFolder(fs::path target, std::string marker)
    : target_(preparedTarget(std::move(target), marker)), marker_(std::move(marker)), staging_(target_) {
  std::error_code ec;
  if (!fs::create_directory(staging_.path(), ec))
    throw Failure(Error{ErrorKind::Runtime, target_.string(), {}, "cannot create a folder beside it: " + ec.message()});
}

void StagingFolder::commit() {
  checkReplaceable(target_, marker_);
  std::error_code ec;
  std::optional<Temporary> old;
  if (fs::exists(target_, ec)) {
    old.emplace(target_); // removed once the new folder is in place
    fs::rename(target_, old->path(), ec);
    if (ec) throw Failure(Error{ErrorKind::Runtime, target_.string(), {}, "cannot move the old folder aside: " + ec.message()});
  }
  try {
    staging_.commit();
  } catch (const Failure&) {
    std::error_code ignored;
    if (old) fs::rename(old->path(), target_, ignored); // put the old one back
    throw;
  }
}

} // namespace btfx::capture
