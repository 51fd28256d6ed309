#pragma once
// The CI image-diff harness: compares a render with tests/references/<name>.png, prints PSNR and the
// largest difference, and on failure writes <name>.actual.png and <name>.diff.png to the test output
// folder. References are rewritten only when BTFX_UPDATE_REFERENCES=1 is set (a deliberate act:
// `BTFX_UPDATE_REFERENCES=1 ctest -L gpu`, then review and commit the images).
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "image/image_diff.h"

namespace btfx::test {

inline std::filesystem::path referencePath(const std::string& name) {
  return std::filesystem::path(BTFX_SOURCE_DIR) / "tests" / "references" / (name + ".png");
}

inline void checkAgainstReference(const std::string& name, const image::ImageData& actual,
                                  const image::DiffTolerance& tolerance = {}) {
  const std::filesystem::path ref = referencePath(name);
  const char* update = std::getenv("BTFX_UPDATE_REFERENCES");
  if (update && std::string(update) == "1") {
    image::writeImage(ref, actual);
    MESSAGE("rewrote reference " << ref.string());
    return;
  }
  REQUIRE_MESSAGE(std::filesystem::exists(ref),
                  "missing reference " << ref.string() << " (create it with BTFX_UPDATE_REFERENCES=1)");
  const image::DiffReport r = image::compareImages(actual, image::readImage(ref), tolerance);
  REQUIRE_MESSAGE(r.sameSize, "render and reference " << ref.string() << " differ in size");
  MESSAGE(name << ": PSNR " << r.psnr << " dB, largest difference " << r.maxDifference << ", failing pixels "
               << r.failingPixels << " (" << 100.0 * r.failingFraction << "%)");
  if (!r.passed) {
    const std::filesystem::path out = std::filesystem::path(BTFX_TEST_OUTPUT_DIR) / "images";
    std::filesystem::create_directories(out);
    image::writeImage(out / (name + ".actual.png"), actual);
    image::writeImage(out / (name + ".diff.png"), r.difference);
    FAIL_CHECK(name << " differs from its reference beyond the tolerance; wrote " << (out / (name + ".actual.png")).string()
                    << " and " << (out / (name + ".diff.png")).string());
  }
}

} // namespace btfx::test
