// btfx render: one frame of a scene, headless, to PNG (8-bit sRGB) or EXR (linear float).
#include <chrono>
#include <cstdio>
#include <map>

#include "acquire/mesh_io.h"
#include "compress/model_format.h"
#include "engine/cli/command.h"
#include "engine/deformation.h"
#include "engine/device.h"
#include "engine/scene.h"

namespace btfx::cli {
namespace {

// The vertex positions of a deformed copy of the model's mesh read from a file, which must have the
// model's topology: the same vertex count and the same triangles, corner for corner.
std::vector<float> readDeformedPositions(const std::filesystem::path& path, const compress::Model& model) {
  const capture::Mesh mesh = acquire::readMesh(path).take();
  const std::string file = path.string();
  if (mesh.positions.size() != model.mesh.vertexCount())
    throw Failure(inputError(file, "vertex", std::to_string(mesh.positions.size()) + " vertices, the model has " +
                                                 std::to_string(model.mesh.vertexCount()) + ": not the model's topology"));
  if (mesh.triangles.size() != model.mesh.triangleCount())
    throw Failure(inputError(file, "face", std::to_string(mesh.triangles.size()) + " triangles, the model has " +
                                               std::to_string(model.mesh.triangleCount()) + ": not the model's topology"));
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (size_t c = 0; c < 3; ++c)
      if (mesh.triangles[t][c] != model.mesh.indices[t * 3 + c])
        throw Failure(inputError(file, "face " + std::to_string(t), "its vertices differ from the model's triangle " +
                                                                        std::to_string(t) + ": not the model's topology"));
  std::vector<float> positions;
  positions.reserve(mesh.positions.size() * 3);
  for (const capture::Vec3& p : mesh.positions) positions.insert(positions.end(), {p.x, p.y, p.z});
  return positions;
}

} // namespace

Command addRenderCommand(CLI::App& root) {
  CLI::App* app = root.add_subcommand("render", "Render a scene (scenes/README.md) headless to a PNG or EXR image");
  struct Options {
    std::string scene, out, model;
    engine::RenderPath path = engine::RenderPath::Decode;
    bool validate = false;
  };
  auto o = std::make_shared<Options>();
  app->add_option("scene", o->scene, "Scene file (JSON)")->required();
  app->add_option("-o,--output", o->out, "Image to write: .png (8-bit sRGB) or .exr (linear float)")->required();
  app->add_option("--model", o->model, "Compressed model to draw (overrides the scene's \"model\")");
  app->add_option("--path", o->path, "decode: textures decoded into a cache, then blended; factored: each fragment sums the terms")
      ->transform(CLI::CheckedTransformer(std::map<std::string, engine::RenderPath>{{"decode", engine::RenderPath::Decode},
                                                                                    {"factored", engine::RenderPath::Factored}}));
  app->add_flag("--validate", o->validate, "Run with the Vulkan validation layer");
  return {app, [o] {
            engine::Scene scene = engine::readScene(o->scene);
            const std::filesystem::path modelPath = o->model.empty() ? scene.model : std::filesystem::path(o->model);
            if (modelPath.empty()) throw Failure(inputError(o->scene, "model", "missing field (or give --model)"));
            const compress::Model model = compress::readModel(modelPath).take();
            if (scene.twistDegreesPerUnit != 0)
              scene.view.deformedPositions = engine::twistPositions(model.mesh.positions, scene.twistDegreesPerUnit);
            if (!scene.deformedMesh.empty()) scene.view.deformedPositions = readDeformedPositions(scene.deformedMesh, model);
            scene.view.path = o->path;
            engine::DeviceOptions options;
            options.validation = o->validate || engine::kValidationByDefault;
            auto device = engine::Device::create(options).take();
            const auto t0 = std::chrono::steady_clock::now();
            const engine::ImageData image = engine::renderBtfModel(*device, model, scene.view);
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            engine::writeImage(o->out, image);
            std::printf("rendered %s (%zu polygons) %dx%d through the %s path in %.1f ms: %s\n", modelPath.c_str(),
                        model.polygonCount(), image.width, image.height, engine::renderPathName(o->path), ms, o->out.c_str());
            if (device->validationMessageCount() != 0)
              throw Failure(runtimeError(std::to_string(device->validationMessageCount()) + " Vulkan validation messages"));
          }};
}

} // namespace btfx::cli
