// btfx render: one frame of a scene, headless, to PNG (8-bit sRGB) or EXR (linear float).
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

#include "acquire/mesh_io.h"
#include "format/model_format.h"
#include "cli/command.h"
#include "engine/render/database_source.h"
#include "engine/render/deformation.h"
#include "engine/vk/device.h"
#include "engine/render/scene.h"

namespace btfx::cli {
namespace {

// The vertex positions of a deformed copy of the model's mesh read from a file, which must have the
// model's topology: the same vertex count and the same triangles, corner for corner.
std::vector<float> readDeformedPositions(const std::filesystem::path& path, const format::Mesh& model) {
  const capture::Mesh mesh = acquire::readMesh(path).take();
  const std::string file = path.string();
  if (mesh.positions.size() != model.vertexCount())
    throw Failure(inputError(file, "vertex", std::to_string(mesh.positions.size()) + " vertices, the model has " +
                                                 std::to_string(model.vertexCount()) + ": not the model's topology"));
  if (mesh.triangles.size() != model.triangleCount())
    throw Failure(inputError(file, "face", std::to_string(mesh.triangles.size()) + " triangles, the model has " +
                                               std::to_string(model.triangleCount()) + ": not the model's topology"));
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (size_t c = 0; c < 3; ++c)
      if (mesh.triangles[t][c] != model.indices[t * 3 + c])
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
    std::string scene, out, model, database;
    engine::RenderPath path = engine::RenderPath::Decode;
    bool validate = false, transparent = false, noAlpha = false;
  };
  auto o = std::make_shared<Options>();
  app->add_option("scene", o->scene, "Scene file (JSON)")->required();
  app->add_option("-o,--output", o->out, "Image to write: .png (8-bit sRGB) or .exr (linear float)")->required();
  app->add_option("--model", o->model, "Compressed model to draw (overrides the scene's \"model\")");
  app->add_option("--database", o->database, "Draw a raw BTF database instead, uncompressed (the reference; decode path only)")
      ->excludes("--model");
  app->add_option("--path", o->path, "decode: textures decoded into a cache, then blended; factored: each fragment sums the terms")
      ->transform(CLI::CheckedTransformer(std::map<std::string, engine::RenderPath>{{"decode", engine::RenderPath::Decode},
                                                                                    {"factored", engine::RenderPath::Factored}}));
  app->add_flag("--transparent", o->transparent,
                "Leave the frame transparent (alpha 0) where the model does not cover it: for compositing, and for "
                "`btfx diff --covered` against a photograph");
  app->add_flag("--no-alpha", o->noAlpha, "Draw opaque even where the model has alpha (paper 5.2 blending off)");
  app->add_flag("--validate", o->validate, "Run with the Vulkan validation layer");
  return {app, [o] {
            engine::Scene scene = engine::readScene(o->scene);
            engine::DeviceOptions options;
            options.validation = o->validate || engine::kValidationByDefault;
            std::filesystem::path drawn;
            std::optional<format::Model> model;
            if (!o->database.empty()) {
              drawn = o->database;
              if (o->path == engine::RenderPath::Factored)
                throw Failure(inputError(o->database, "", "a raw database has no factors: the factored path needs a compressed model"));
            } else {
              drawn = o->model.empty() ? scene.model : std::filesystem::path(o->model);
              if (drawn.empty()) throw Failure(inputError(o->scene, "model", "missing field (or give --model or --database)"));
              model = format::readModel(drawn).take();
            }
            auto device = engine::Device::create(options).take();
            std::unique_ptr<engine::TextureSource> source;
            if (model)
              source = std::make_unique<engine::ModelTextureSource>(*device, *model);
            else
              source = std::make_unique<engine::DatabaseTextureSource>(drawn);
            const format::Mesh& mesh = source->mesh();
            if (scene.twistDegreesPerUnit != 0)
              scene.view.deformedPositions = engine::twistPositions(mesh.positions, scene.twistDegreesPerUnit);
            if (!scene.deformedMesh.empty()) scene.view.deformedPositions = readDeformedPositions(scene.deformedMesh, mesh);
            scene.view.path = o->path;
            if (o->transparent) scene.view.background[3] = 0.0f;
            scene.view.alpha = !o->noAlpha;
            const auto t0 = std::chrono::steady_clock::now();
            const image::ImageData image = engine::renderView(*device, *source, scene.view);
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            image::writeImage(o->out, image);
            std::printf("rendered %s (%zu polygons) %dx%d through the %s path in %.1f ms: %s\n", drawn.c_str(),
                        mesh.triangleCount(), image.width, image.height, engine::renderPathName(o->path), ms, o->out.c_str());
            device->throwOnValidationMessages();
          }};
}

} // namespace btfx::cli
