// btfx diff: compare two images the way CI compares renders with references.
#include <cstdio>

#include "cli/command.h"
#include "image/image_diff.h"

namespace btfx::cli {

Command addDiffCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand(
      "diff", "Compare an image with a reference (8-bit sRGB codes); exit 1 when more pixels than allowed differ");
  struct Options {
    std::string actual, reference, differenceOut;
    image::DiffTolerance tolerance;
  };
  auto o = std::make_shared<Options>();
  app->add_option("actual", o->actual, "Image to check (.png or .exr)")->required();
  app->add_option("reference", o->reference, "Reference image (.png or .exr)")->required();
  app->add_option("--tolerance", o->tolerance.perChannel, "Largest channel difference a pixel may have, in 8-bit codes")
      ->capture_default_str()->check(CLI::Range(0, 255));
  app->add_option("--max-failing", o->tolerance.maxFailingFraction, "Largest fraction of failing pixels that still passes")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  app->add_option("--min-psnr", o->tolerance.minPsnr, "Smallest PSNR (dB) that still passes")->check(CLI::Range(0.0, 200.0));
  app->add_flag("--covered", o->tolerance.coveredOnly,
                "Compare colour only where ACTUAL has alpha 1 (a render over a transparent background vs a photograph)");
  app->add_option("--difference", o->differenceOut, "Write the difference image here (x8, .png or .exr)");
  return {app, [o] {
            const image::ImageData a = image::readImage(o->actual), b = image::readImage(o->reference);
            const image::DiffReport r = image::compareImages(a, b, o->tolerance);
            if (!r.sameSize)
              throw Failure(inputError(o->actual, "size",
                                       std::to_string(a.width) + "x" + std::to_string(a.height) + " but the reference is " +
                                           std::to_string(b.width) + "x" + std::to_string(b.height)));
            std::printf("PSNR %.2f dB, largest difference %d, failing pixels %zu of %zu (%.4f%%): %s\n", r.psnr,
                        r.maxDifference, r.failingPixels, r.comparedPixels, 100.0 * r.failingFraction, r.passed ? "pass" : "FAIL");
            if (!o->differenceOut.empty()) image::writeImage(o->differenceOut, r.difference);
            if (!r.passed) throw Failure(runtimeError("images differ beyond the tolerance"));
          }};
}

} // namespace btfx::cli
