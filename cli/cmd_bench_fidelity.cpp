// btfx bench fidelity: renders of a model or raw database against a synthetic capture's ground truth,
// captured and off the lattice (bench/fidelity.h), as a table per group and CSV per frame.
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "base/atomic_file.h"
#include "base/progress.h"
#include "bench/fidelity.h"
#include "cli/command.h"
#include "engine/vk/device.h"

namespace btfx::cli {

Command addBenchFidelityCommand(CLI::App& root) {
  struct Options {
    std::string truth, drawn, csv, worst, reference;
    bench::FidelityOptions fidelity;
    bool validate = false, noAlpha = false;
    double minCaptured = 0, maxCost = -1;
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = root.get_subcommand("bench")->add_subcommand(
      "fidelity", "PSNR and SSIM of renders against a synthetic capture's ground truth: captured, view off, light off, both off");
  app->add_option("truth", o->truth, "Ground-truth folder (DIR-truth of btfx synth)")->required();
  app->add_option("drawn", o->drawn, "Compressed model (.btfm) or raw BTF database (.btfdb) of that capture")->required();
  app->add_option("--path", o->fidelity.path, "decode | factored (compressed models only)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, engine::RenderPath>{{"decode", engine::RenderPath::Decode},
                                                                                    {"factored", engine::RenderPath::Factored}}));
  app->add_flag("--no-alpha", o->noAlpha, "Draw opaque even where the model has alpha");
  app->add_option("-o,--worst", o->worst, "Folder for each group's worst frame: NAME.render.png, NAME.truth.png, NAME.diff.png");
  app->add_option("--csv", o->csv, "Also write one row per frame as CSV here");
  app->add_option("--min-captured-psnr", o->minCaptured,
                  "Exit 1 if the captured group's mean PSNR is below this (dB): a regression check for CI");
  app->add_option("--reference", o->reference,
                  "Also render the truth with this model or database (the raw database the model was compressed from, "
                  "say) and report what the drawn one loses against it, group by group");
  app->add_option("--max-compression-cost", o->maxCost,
                  "With --reference: exit 1 if the captured group's mean PSNR is more than this many dB below the "
                  "reference's (compression's cost at captured conditions): a regression check for CI")
      ->check(CLI::Range(0.0, 100.0));
  app->add_flag("--validate", o->validate, "Run with the Vulkan validation layer");
  return {app, [o] {
            if (o->maxCost >= 0 && o->reference.empty())
              throw Failure(inputError("", "--max-compression-cost", "needs --reference (the database to compare with)"));
            engine::DeviceOptions options;
            options.validation = o->validate;
            auto device = engine::Device::create(options).take();
            bench::FidelityOptions f = o->fidelity;
            f.alpha = !o->noAlpha;
            f.worstDir = o->worst;
            bench::FidelityReport report, reference;
            {
              const size_t views = bench::fidelityFrameCount(o->truth);
              Progress progress("fidelity", o->reference.empty() ? views : 2 * views);
              report = bench::runFidelity(*device, o->truth, o->drawn, f, [&] { progress.advance(); });
              if (!o->reference.empty()) {
                bench::FidelityOptions r = f;
                r.worstDir.clear(); // the worst frames are the drawn model's
                reference = bench::runFidelity(*device, o->truth, o->reference, r, [&] { progress.advance(); });
              }
            }
            std::printf("%s against %s (%s path, PSNR and SSIM over the true object mask):\n", o->drawn.c_str(),
                        o->truth.c_str(), engine::renderPathName(f.path));
            std::fputs(bench::formatFidelity(report).c_str(), stdout);
            if (!o->reference.empty()) {
              std::printf("against %s, the same conditions:\n", o->reference.c_str());
              std::fputs(bench::formatFidelityCost(report, reference).c_str(), stdout);
            }
            if (!o->csv.empty()) {
              const std::string csv = bench::formatFidelityCsv(report);
              writeTextAtomic(o->csv, csv);
            }
            device->throwOnValidationMessages();
            const bench::FidelityGroupSummary& captured = report.groups[int(bench::FidelityGroup::Captured)];
            if (o->minCaptured > 0 && (captured.frames == 0 || captured.meanPsnr < o->minCaptured))
              throw Failure(runtimeError("captured conditions: mean PSNR " + std::to_string(captured.meanPsnr) +
                                         " dB, below --min-captured-psnr " + std::to_string(o->minCaptured)));
            if (o->maxCost >= 0) {
              const double cost = bench::fidelityCost(captured, reference.groups[int(bench::FidelityGroup::Captured)]);
              if (!(cost <= o->maxCost))
                throw Failure(runtimeError("captured conditions: " + o->drawn + " is " + std::to_string(cost) + " dB below " +
                                           o->reference + ", more than --max-compression-cost " + std::to_string(o->maxCost)));
            }
          }};
}

} // namespace btfx::cli
