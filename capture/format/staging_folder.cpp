#include "capture/format/staging_folder.h"

#include "base/atomic_file.h" // temporarySibling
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

} // namespace

StagingFolder::StagingFolder(fs::path target, std::string marker)
    : target_(std::move(target)), marker_(std::move(marker)) {
  if (target_.filename().empty()) target_ = target_.parent_path(); // "out/cap/" names "out/cap"
  checkReplaceable(target_, marker_);
  std::error_code ec;
  if (!target_.parent_path().empty()) fs::create_directories(target_.parent_path(), ec);
  staging_ = temporarySibling(target_);
  if (!fs::create_directory(staging_, ec))
    throw Failure(Error{ErrorKind::Runtime, staging_.string(), {}, "cannot create the folder: " + ec.message()});
}

StagingFolder::~StagingFolder() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagingFolder::commit() {
  checkReplaceable(target_, marker_);
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_, ec)) {
    old = temporarySibling(target_);
    fs::rename(target_, old, ec);
    if (ec) throw Failure(Error{ErrorKind::Runtime, target_.string(), {}, "cannot move the old folder aside: " + ec.message()});
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code ignored;
    if (!old.empty()) fs::rename(old, target_, ignored); // put the old one back
    throw Failure(Error{ErrorKind::Runtime, target_.string(), {}, "cannot rename the finished folder into place: " + ec.message()});
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

} // namespace btfx::capture
