#include "base/temporary.h"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <unistd.h>

#include "base/error.h"

namespace btfx {
namespace fs = std::filesystem;
namespace {

struct Registry {
  std::mutex mutex;
  std::map<uint64_t, Temporary*> live; // by registration order
  uint64_t next = 0;
  bool dying = false; // the handler is removing everything: no new temporary, no commit
};

// Never destroyed: the handler thread may use it while static destructors run.
Registry& registry() {
  static Registry* r = new Registry;
  return *r;
}

std::atomic<unsigned> gCounter{0};

[[noreturn]] void waitForExit() {
  for (;;) ::pause();
}

// The registry's lock, unless the process is being ended by a signal: then this thread waits for it.
std::unique_lock<std::mutex> lockUnlessDying() {
  std::unique_lock lock(registry().mutex);
  if (registry().dying) {
    lock.unlock();
    waitForExit();
  }
  return lock;
}

bool allDigits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// Removes "<stem>.tmp-<pid>-<n><ext>" beside target where process <pid> is gone (a killed run's).
void removeStale(const fs::path& target) {
  const std::string stem = target.stem().string() + ".tmp-", ext = target.extension().string();
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  fs::directory_iterator it(dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= stem.size() + ext.size() || name.compare(0, stem.size(), stem) != 0 ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
      continue;
    const std::string_view middle = std::string_view(name).substr(stem.size(), name.size() - stem.size() - ext.size());
    const size_t dash = middle.find('-');
    if (dash == std::string_view::npos || !allDigits(middle.substr(0, dash)) || !allDigits(middle.substr(dash + 1)) ||
        dash > 10)
      continue;
    const long pid = std::strtol(std::string(middle.substr(0, dash)).c_str(), nullptr, 10);
    if (pid <= 0 || pid > long(INT32_MAX) || pid == long(::getpid()) || ::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

// True where target lies inside a live temporary folder of this run (nothing stale can be there).
bool insideLiveTemporary(const Registry& r, const fs::path& target) {
  const std::string parent = target.parent_path().string();
  for (const auto& [id, t] : r.live) {
    const std::string& temp = t->path().native();
    if (parent.size() >= temp.size() && parent.compare(0, temp.size(), temp) == 0 &&
        (parent.size() == temp.size() || parent[temp.size()] == '/'))
      return true;
  }
  return false;
}

struct Fault {
  std::string stage;
  int signal = 0;
};

Fault faultFromEnvironment() {
  const char* v = std::getenv("BTFX_FAULT");
  if (!v) return {};
  const std::string s = v;
  const size_t eq = s.find('=');
  if (eq == std::string::npos) return {};
  const std::string sig = s.substr(eq + 1);
  const int n = sig == "INT" ? SIGINT : sig == "TERM" ? SIGTERM : sig == "HUP" ? SIGHUP : 0;
  return {s.substr(0, eq), n};
}

const char* signalName(int sig) {
  switch (sig) {
  case SIGINT: return "SIGINT";
  case SIGTERM: return "SIGTERM";
  case SIGHUP: return "SIGHUP";
  default: return "a signal";
  }
}

} // namespace

void installFaultHandlers() {
  std::signal(SIGXFSZ, SIG_IGN); // a write past `ulimit -f` then fails with EFBIG and is reported
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
  pthread_sigmask(SIG_BLOCK, &set, nullptr); // inherited by every thread started from here on
  std::thread([set] {
    int sig = 0;
    while (sigwait(&set, &sig) != 0) {
    }
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    r.dying = true;
    std::string targets;
    for (const auto& [id, t] : r.live) // the outputs, not the files inside a temporary folder
      if (!insideLiveTemporary(r, t->target())) targets += (targets.empty() ? "" : ", ") + t->target().string();
    for (const auto& [id, t] : r.live) {
      std::error_code ignored;
      fs::remove_all(t->path(), ignored);
    }
    const std::string line = std::string(::isatty(2) ? "\n" : "") + "btfx: interrupted by " + signalName(sig) +
                             (targets.empty() ? "" : ": not written: " + targets + " (temporaries removed)") + "\n";
    if (::write(2, line.data(), line.size()) < 0) {
    }
    ::_exit(128 + sig);
  }).detach();
}

Temporary::Temporary(fs::path target) : target_(std::move(target)) {
  temp_ = target_;
  temp_.replace_filename(target_.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                         std::to_string(gCounter++) + target_.extension().string());
  // The extension stays last so that libraries choosing a codec by it (OpenCV, OpenEXR) still can.
  auto lock = lockUnlessDying();
  Registry& r = registry();
  if (!insideLiveTemporary(r, target_)) removeStale(target_);
  id_ = r.next++;
  r.live[id_] = this;
}

Temporary::~Temporary() {
  if (done_) return;
  auto lock = lockUnlessDying();
  std::error_code ignored;
  fs::remove_all(temp_, ignored);
  registry().live.erase(id_);
}

void Temporary::commit() {
  auto lock = lockUnlessDying();
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove_all(temp_, ignored);
  }
  registry().live.erase(id_);
  done_ = true;
  if (ec) throw Failure(Error{ErrorKind::Runtime, target_.string(), {}, "cannot rename the finished output into place: " + ec.message()});
}

void removeStaleTemporaries(const fs::path& target) {
  auto lock = lockUnlessDying();
  removeStale(target);
}

void faultPoint(std::string_view stage) {
  static const Fault fault = faultFromEnvironment();
  static std::atomic<bool> fired{false};
  if (fault.signal == 0 || stage != fault.stage || fired.exchange(true)) return;
  ::kill(::getpid(), fault.signal); // to the process: the handler thread takes it
  waitForExit();
}

} // namespace btfx
