#pragma once
// The one mechanism for temporaries: every output btfx writes (a file, or a folder written in full) is
// made under a temporary name beside its target, "<stem>.tmp-<pid>-<n><ext>", registered here, and
// renamed into place when complete. What can end a run before that leaves nothing behind:
// - an exception or an early return: the Temporary's destructor removes it;
// - SIGINT, SIGTERM, SIGHUP: the handler thread (installFaultHandlers) removes every registered
//   temporary, prints one line naming the outputs not written, and exits 128 + the signal;
// - a file-size limit or a full disk: SIGXFSZ is ignored, so the write fails with EFBIG/ENOSPC and
//   the writer reports it naming the output;
// - SIGKILL or a power cut: the next run on the same output removes the temporaries whose process is gone.
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace btfx {

// Call first in main(), before any thread starts: blocks SIGINT, SIGTERM and SIGHUP in every thread
// and starts the thread that waits for them; ignores SIGXFSZ. Without it (library tests), temporaries
// are still removed on unwinding.
void installFaultHandlers();

class Temporary {
public:
  // Registers a fresh temporary name beside target (created by the caller) and removes the temporaries
  // of earlier runs on the same target whose process no longer exists.
  explicit Temporary(std::filesystem::path target);
  ~Temporary(); // removes the temporary (file or folder) unless committed
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;

  const std::filesystem::path& path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  // Renames the temporary onto the target (replacing a file; a folder target must not exist). Throws
  // Failure(Runtime) naming the target. Never races the signal handler: a run being interrupted stops here.
  void commit();

private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  uint64_t id_ = 0; // in the registry
  bool done_ = false;
};

// Removes the temporaries of earlier runs on target whose process is gone (a Temporary does this for its
// own target; a command calls it at its start for outputs whose temporaries it makes only late).
void removeStaleTemporaries(const std::filesystem::path& target);

// Test hook: where the environment variable BTFX_FAULT is "STAGE=SIGNAL" (SIGNAL one of INT, TERM,
// HUP), the first call with that stage sends the signal to the process and waits for the handler to
// end it, so that tests interrupt a command at a named point, deterministically. Stages: "write" (an
// output's first bytes, while its temporaries exist), "polygon" (btfx compress: a polygon done, before
// the model's temporary exists).
void faultPoint(std::string_view stage);

} // namespace btfx
