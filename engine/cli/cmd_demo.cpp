// btfx demo: the main job on the embedded default. It runs every stage that exists today and says
// which stages are still to come, then writes the images and a speed-against-error report.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "compress/base/atomic_file.h"
#include "engine/cli/command.h"
#include "engine/decode_pass.h"
#include "engine/device.h"
#include "engine/lit_mesh_pass.h"

namespace btfx::cli {
namespace {

struct Stage {
  std::string name;
  double milliseconds;
  std::string error; // what the stage's accuracy was measured as
};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

Command addDemoCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand("demo", "Run the whole pipeline on the built-in default and write images and a report");
  struct Options {
    std::string out = "btfx-demo";
    std::vector<int> size{640, 480};
    bool validate = false;
  };
  auto o = std::make_shared<Options>();
  app->add_option("-o,--out", o->out, "Output folder")->capture_default_str();
  app->add_option("--size", o->size, "Image width and height")->expected(2)->capture_default_str()->check(CLI::Range(16, 8192));
  app->add_flag("--validate", o->validate, "Run with the Vulkan validation layer");
  return {app, [o] {
            std::filesystem::create_directories(o->out);
            std::vector<Stage> stages;
            engine::DeviceOptions options;
            options.validation = o->validate || engine::kValidationByDefault;
            auto t0 = std::chrono::steady_clock::now();
            auto device = engine::Device::create(options).take();
            stages.push_back({"vulkan device: " + device->name(), msSince(t0), "-"});

            // Raster path: a lit mesh, headless.
            t0 = std::chrono::steady_clock::now();
            const auto scene = engine::defaultLitMeshScene(o->size[0], o->size[1]);
            const engine::ImageData image = engine::renderLitMesh(*device, scene);
            const std::filesystem::path imagePath = std::filesystem::path(o->out) / "lit_mesh.png";
            engine::writeImage(imagePath, image);
            stages.push_back({"render lit mesh " + std::to_string(o->size[0]) + "x" + std::to_string(o->size[1]),
                              msSince(t0), "-"});

            // Compute path: decode 27 conditions (nine view x light samples at three vertices) of 136 texels
            // from 24 terms, against a double-precision CPU reference.
            const uint32_t texels = 136, terms = 24, conditions = 27;
            std::mt19937 rng(1);
            std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
            std::vector<float> basis(texels * terms), coefficients(conditions * terms), dc(conditions);
            for (float& x : basis) x = uniform(rng);
            for (float& x : coefficients) x = uniform(rng);
            for (float& x : dc) x = 100.0f * uniform(rng);
            engine::DecodePass pass(*device);
            t0 = std::chrono::steady_clock::now();
            const std::vector<float> decoded = pass.decode({texels, terms, conditions, basis, coefficients, dc});
            const double decodeMs = msSince(t0);
            double worst = 0;
            for (uint32_t c = 0; c < conditions; ++c)
              for (uint32_t t = 0; t < texels; ++t) {
                double sum = dc[c];
                for (uint32_t k = 0; k < terms; ++k) sum += double(coefficients[c * terms + k]) * basis[k * texels + t];
                worst = std::max(worst, std::abs(sum - decoded[c * texels + t]));
              }
            char err[64];
            std::snprintf(err, sizeof err, "max |gpu - cpu| = %.2e", worst);
            stages.push_back({"decode 27 textures x 136 texels x 24 terms (compute)", decodeMs, err});

            std::string report = "stage,milliseconds,error\n";
            std::printf("%-58s %10s  %s\n", "stage", "ms", "error");
            for (const Stage& s : stages) {
              std::printf("%-58s %10.2f  %s\n", s.name.c_str(), s.milliseconds, s.error.c_str());
              report += "\"" + s.name + "\"," + std::to_string(s.milliseconds) + ",\"" + s.error + "\"\n";
            }
            const std::filesystem::path reportPath = std::filesystem::path(o->out) / "report.csv";
            writeFileAtomic(reportPath, std::as_bytes(std::span(report.data(), report.size())));
            std::printf("wrote %s and %s\n", imagePath.c_str(), reportPath.c_str());
            std::printf("not yet in the demo: virtual capture (btfx synth), acquisition, compression of a captured BTF,\n"
                        "and rendering of compressed models; each joins this command as it lands.\n");
            if (device->validationMessageCount() != 0)
              throw Failure(runtimeError(std::to_string(device->validationMessageCount()) + " Vulkan validation messages"));
          }};
}

} // namespace btfx::cli
