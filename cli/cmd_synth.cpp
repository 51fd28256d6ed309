// btfx synth: the virtual capture platform. Photographs a built-in object on the paper's rig (or a small
// one) and writes a btfx-capture set (capture/FORMAT.md) with its ground truth beside it in DIR-truth/.
#include <cstdio>

#include "capture/objects/object.h"
#include "capture/synth/synth.h"
#include "cli/command.h"

namespace btfx::cli {

Command addSynthCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand(
      "synth", "Photograph a built-in object (postbox, can, bear) on a virtual capture rig and write a capture set "
               "(capture/FORMAT.md), with its ground truth in DIR-truth/");
  auto o = std::make_shared<capture::SynthOptions>();
  auto size = std::make_shared<std::vector<int>>(std::vector<int>{512, 512});
  app->add_option("object", o->object, "Built-in object: postbox, can or bear")
      ->required()
      ->check(CLI::IsMember({"postbox", "can", "bear"}));
  app->add_option("-o,--output", o->output, "Capture folder to write (replaced if it is an earlier capture)")->required();
  app->add_option("--size", *size, "Image width and height in pixels")->expected(2)->capture_default_str();
  app->add_option("--rig", o->rig, "default: the paper's (12 turntable x 3 cameras x 12 lamp-circle x 6 lamps); "
                                   "small: 4 x 2 x 4 x 3 for tests")
      ->check(CLI::IsMember({"default", "small"}))
      ->capture_default_str();
  app->add_option("--noise", o->noiseSigma, "Camera read noise, standard deviation in 8-bit code values")
      ->check(CLI::Range(0.0, 64.0))
      ->capture_default_str();
  app->add_flag("--scan", o->scan, "Also write scan.ply: the true mesh in a random pose with range noise");
  app->add_option("--seed", o->seed, "Seed of the noise, the scan pose and the ground-truth views")->capture_default_str();
  app->add_option("--triangles", o->triangles, "Triangle count of the object's true mesh (about)")
      ->check(CLI::Range(capture::kMinTriangles, capture::kMaxTriangles))
      ->capture_default_str();
  app->add_option("--threads", o->threads, "Worker threads (0: one per core)")->check(CLI::Range(0, 256))->capture_default_str();
  app->add_option("--truth-views", o->novelViews, "Ground-truth images of each kind: on the lattice, off it at random, and the view, the light or both half a step off (capture/FORMAT.md)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  app->add_flag("!--no-truth", o->truth, "Do not write the ground-truth folder");
  return {app, [o, size] {
            o->width = (*size)[0];
            o->height = (*size)[1];
            o->latticeViews = o->novelViews;
            const capture::SynthReport r = capture::runSynth(*o);
            std::printf("btfx synth: %s, %zu triangles, %zu images + %zu missing at %dx%d -> %s\n", o->object.c_str(),
                        r.triangles, r.images, r.missing, o->width, o->height, r.capture.string().c_str());
            if (!r.truth.empty()) std::printf("  ground truth: %zu views -> %s\n", r.truthViews, r.truth.string().c_str());
            std::printf("  time: object %.2f s, capture %.2f s, truth %.2f s, total %.2f s\n", r.objectSeconds,
                        r.captureSeconds, r.truthSeconds, r.totalSeconds);
          }};
}

} // namespace btfx::cli
