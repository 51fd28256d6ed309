// btfx inspect MODEL: per-method terms, bytes, error and timing of a compressed model.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "base/error.h"
#include "format/model_format.h"
#include "cli/command.h"

namespace btfx::cli {

Command addInspectCommand(CLI::App& root) {
  auto path = std::make_shared<std::string>();
  CLI::App* app = root.add_subcommand("inspect", "Summarise a compressed model: terms, bytes, error, timing");
  app->add_option("model", *path, "compressed model file")->required();
  return {app, [path] {
            const format::Model model = format::readModel(*path).take();
            const format::Grid& g = model.grid;
            std::printf("%s: version %u, %zu polygons, %zu vertices, %u channels, %zu texels x %zux%zu views x "
                        "%zux%zu lights, %ju bytes\n",
                        path->c_str(), format::kModelVersion, model.polygonCount(), model.mesh.vertexCount(),
                        model.channels, g.texels, g.viewTheta, g.viewPhi, g.lightTheta, g.lightPhi,
                        std::uintmax_t(std::filesystem::file_size(*path)));
            size_t present = 0;
            for (size_t p = 0; p < model.polygonCount(); ++p)
              for (size_t t = 0; t < g.textures(); ++t) present += model.present(p, t) ? 1 : 0;
            const double all = double(model.polygonCount() * g.textures());
            std::printf("lattice: view elevations from %g deg, light elevations from %g deg; steps (deg) view %g x %g, "
                        "light %g x %g; %zu of %.0f textures present (%.1f%%)\n",
                        double(model.viewElevationStartDeg), double(model.lightElevationStartDeg),
                        double(model.stepDegrees[0]), double(model.stepDegrees[1]), double(model.stepDegrees[2]),
                        double(model.stepDegrees[3]), present, all, 100.0 * double(present) / all);
            size_t translucent = 0;
            for (size_t p = 0; p < model.polygonCount(); ++p) translucent += model.alphaChannel(p) ? 1 : 0;
            if (model.hasAlpha())
              std::printf("alpha: %zu of %zu polygons translucent (rows alpha:METHOD; opaque ones store nothing)\n",
                          translucent, model.polygonCount());
            else
              std::printf("alpha: none\n");
            std::printf("colour: %s\n", model.colourSpace == format::ColourSpace::LumChroma
                                             ? "lum/chroma (Y = (R+G+B)/sqrt3, C1 = (R-G)/sqrt2, C2 = (R+G-2B)/sqrt6)"
                                             : "RGB");
            struct Sum {
              size_t tensors = 0, terms = 0, maxTerms = 0, iterations = 0, unmet = 0;
              double bytes = 0, worstRatio = 0;
            };
            std::map<std::string, Sum> byMethod;
            // A colour-mode polygon is one tensor: its channel 1 and 2 entries add their DC bytes only.
            auto add = [&](const format::ModelChannel& t, const std::string& prefix, bool holdsTerms = true) {
              Sum& s = byMethod[prefix + std::string(format::methodName(t.method))];
              s.tensors += holdsTerms ? 1 : 0;
              const bool tucker = t.method == format::Method::Tucker;
              const size_t terms = tucker ? t.tucker.ranks[0] : t.terms.terms(); // tucker: texel basis size
              s.terms += terms;
              s.maxTerms = std::max(s.maxTerms, terms);
              s.iterations += t.powerIterations;
              double dims = 0;
              for (size_t d : t.terms.dims) dims += double(d);
              s.bytes += (tucker ? double(format::tuckerBytes(t.tucker)) : double(t.terms.terms()) * dims * t.terms.bits / 8) +
                         2.0 * double(t.dc.factored() ? t.dc.factors.q[0].size() + t.dc.factors.q[1].size() : t.dc.q.size());
              const double ratio = t.targetSquared > 0 ? t.residualSquared / t.targetSquared : 0;
              s.worstRatio = std::max(s.worstRatio, ratio);
              s.unmet += ratio > 1 ? 1 : 0;
            };
            if (std::any_of(model.tensors.begin(), model.tensors.end(), [](const format::ModelChannel& t) { return t.method == format::Method::Colour; }))
              std::printf("colour-mode rows: one tensor per polygon for its three colour channels\n");
            for (size_t i = 0; i < model.tensors.size(); ++i) {
              const format::ModelChannel& t = model.tensors[i];
              add(t, "", t.method != format::Method::Colour || i % model.channels == 0);
            }
            for (size_t p = 0; p < model.polygonCount(); ++p)
              if (const format::ModelChannel* a = model.alphaChannel(p)) add(*a, "alpha:");
            std::printf("%-10s %8s %10s %9s %12s %10s %12s %6s\n", "method", "tensors", "avg terms", "max",
                        "avg bytes", "it/term", "worst R2/tgt", "unmet");
            for (const auto& [name, s] : byMethod)
              std::printf("%-10s %8zu %10.2f %9zu %12.0f %10.1f %12.4f %6zu\n", name.c_str(), s.tensors,
                          double(s.terms) / double(s.tensors), s.maxTerms, s.bytes / double(s.tensors),
                          s.terms ? double(s.iterations) / double(s.terms) : 0.0, s.worstRatio, s.unmet);
          }};
}

} // namespace btfx::cli
