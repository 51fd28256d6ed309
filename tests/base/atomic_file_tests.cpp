#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "base/atomic_file.h"

using namespace btfx;
namespace fs = std::filesystem;

namespace {
fs::path freshDir(const char* name) {
  fs::path dir = fs::path(BTFX_TEST_OUTPUT_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
std::string slurp(const fs::path& p) {
  // Sized read: GCC 12 -O2 flags istreambuf_iterator with -Wnull-dereference.
  std::string s(fs::file_size(p), '\0');
  std::ifstream(p, std::ios::binary).read(s.data(), std::streamsize(s.size()));
  return s;
}
size_t entries(const fs::path& dir) { return size_t(std::distance(fs::directory_iterator(dir), {})); }
} // namespace

TEST_CASE("an atomic file appears whole on commit and leaves nothing when abandoned") {
  const fs::path dir = freshDir("atomic_file");
  const fs::path target = dir / "model.btfm";
  {
    std::ofstream(target) << "old contents";
  }
  SUBCASE("commit replaces the old file") {
    AtomicFile f(target);
    f.write("new", 3);
    CHECK(slurp(target) == "old contents"); // not visible before commit
    f.commit();
    CHECK(slurp(target) == "new");
    CHECK(entries(dir) == 1);
  }
  SUBCASE("an exception before commit keeps the old file and removes the temporary") {
    try {
      AtomicFile f(target);
      f.write("partial", 7);
      throw std::runtime_error("interrupted");
    } catch (const std::runtime_error&) {
    }
    CHECK(slurp(target) == "old contents");
    CHECK(entries(dir) == 1);
  }
  SUBCASE("writeViaTemporary renames only after the writer returns") {
    writeViaTemporary(dir / "image.png", [](const fs::path& temp) {
      CHECK(temp.extension() == ".png");
      std::ofstream(temp) << "png";
    });
    CHECK(slurp(dir / "image.png") == "png");
    CHECK_THROWS(writeViaTemporary(dir / "broken.png", [](const fs::path& temp) {
      std::ofstream(temp) << "half";
      throw std::runtime_error("codec failed");
    }));
    CHECK_FALSE(fs::exists(dir / "broken.png"));
    CHECK(entries(dir) == 2);
  }
  SUBCASE("a folder that does not exist is a clear runtime error") {
    CHECK_THROWS_AS(AtomicFile(dir / "no" / "such" / "dir" / "x.bin"), Failure);
  }
}

TEST_CASE("a temporary of a run whose process is gone is removed by the next writer of the same output") {
  const fs::path dir = freshDir("temporary_stale");
  const fs::path target = dir / "model.btfm";
  std::ofstream(dir / "model.tmp-2000000000-7.btfm") << "a killed run's";   // no such process
  fs::create_directories(dir / "model.tmp-2000000001-0.btfm" / "inner"); // a folder temporary, too
  std::ofstream(dir / "model.tmp-1-0.btfm") << "a live process's";        // pid 1 exists: left alone
  std::ofstream(dir / "other.tmp-2000000000-7.btfm") << "another output's";
  std::ofstream(dir / "model.tmp-x-7.btfm") << "not a temporary name";
  writeTextAtomic(target, "new");
  CHECK(slurp(target) == "new");
  CHECK_FALSE(fs::exists(dir / "model.tmp-2000000000-7.btfm"));
  CHECK_FALSE(fs::exists(dir / "model.tmp-2000000001-0.btfm"));
  CHECK(fs::exists(dir / "model.tmp-1-0.btfm"));
  CHECK(fs::exists(dir / "other.tmp-2000000000-7.btfm"));
  CHECK(fs::exists(dir / "model.tmp-x-7.btfm"));
}

TEST_CASE("a write error names the output, not its temporary") {
  const fs::path dir = freshDir("temporary_errors");
  try {
    AtomicFile f(dir / "no-such-folder" / "out.btfm");
    FAIL("created a file in a missing folder");
  } catch (const Failure& e) {
    CHECK(e.error().file == (dir / "no-such-folder" / "out.btfm").string());
    CHECK(e.error().message.find("cannot create a file beside it") == 0);
  }
  CHECK(entries(dir) == 0);
}
