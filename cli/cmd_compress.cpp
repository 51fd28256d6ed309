// btfx compress DB -o MODEL: paper section 4 over a raw BTF database (compress/polygon_compressor.h);
// under mpirun, across ranks (cluster/mpi_compress.h), the same bytes.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "base/error.h"
#include "base/progress.h"
#include "base/temporary.h"
#include "cluster/mpi_compress.h"
#include "format/btf_database.h"
#include "format/model_format.h"
#include "compress/polygon_compressor.h"
#include "cli/command.h"

namespace btfx::cli {

Command addCompressCommand(CLI::App& root) {
  struct Options {
    std::string database, output, method = "tpe3", missing = "dc";
    double rssPerTexture = 0, eps = 0;
    size_t maxTerms = 256, threads = 0;
    bool refine = false, doubleSearch = false, zstd = false;
    std::string colour = "rgb", dc = "dense", bits = "16";
  };
  auto o = std::make_shared<Options>();
  CLI::App* app = root.add_subcommand("compress", "Compress a raw BTF database into a model (paper section 4)");
  app->add_option("database", o->database, "raw BTF database (format/FORMATS.md)")->required();
  app->add_option("-o,--output", o->output, "compressed model to write")->required();
  app->add_option("--method", o->method,
                  "svd | tpe3 | tpe4 | tucker | colour (a polygon's 3 colour channels as one texel x view x light x colour tensor; alpha "
                  "by tpe3) | best (per polygon, the fewest bytes of colour and of svd, tpe3, tpe4 per channel tensor)")
      ->check(CLI::IsMember({"svd", "tpe3", "tpe4", "tucker", "colour", "best"}));
  auto* rss = app->add_option("--rss-per-texture", o->rssPerTexture,
                              "stop at ||R|| <= RSS * sqrt(textures) per polygon (default 15, the paper's)");
  auto* eps = app->add_option("--eps", o->eps, "stop at (||R|| / ||A||)^2 < EPS");
  rss->excludes(eps);
  app->add_option("--max-terms", o->maxTerms,
                  "most terms per channel tensor; a TPE tensor it stops short of the rule is also compressed by svd, tpe3 and tpe4 and keeps "
                  "whichever meets the rule in the fewest bytes")
      ->check(CLI::Range(1, 4096));
  app->add_option("--threads", o->threads, "polygons in parallel (0 = all cores)");
  app->add_option("--missing", o->missing,
                  "missing textures: dc (the paper: zeros that count) | weighted (missing entries, EM-filled)")
      ->check(CLI::IsMember({"dc", "weighted"}));
  app->add_flag("--refine", o->refine, "refine the terms jointly by ALS and keep the fewest that meet the rule");
  app->add_option("--colour", o->colour,
                  "colour channels as stored: rgb | lumchroma (orthonormal luminance and two chroma channels; same rule)")
      ->check(CLI::IsMember({"rgb", "lumchroma"}))
      ->capture_default_str();
  app->add_option("--dc", o->dc,
                  "each texture's mean (DC) stored as: dense (2 bytes per texture, the paper's) | factored (its fewest leading view x light "
                  "singular terms within a hundredth of the rule's target; the rest stays in the checked AC part)")
      ->check(CLI::IsMember({"dense", "factored"}))
      ->capture_default_str();
  app->add_option("--bits", o->bits,
                  "bits per stored factor number: 16 (the paper's) | auto (the fewest of 8, 10, 12 with which each tensor still meets the rule; "
                  "16 where none does; tucker stays 16)")
      ->check(CLI::IsMember({"16", "auto"}))
      ->capture_default_str();
  app->add_flag("--zstd", o->zstd, "zstd-code each tensor's factor numbers in the file (lossless; decoded at load)");
  app->add_flag("--double-search", o->doubleSearch,
                "run the power method's passes in double instead of float (slower; error norms and the rule are double either way)");
  return {app, [o, rss, eps] {
            compress::CompressOptions options;
            format::Method method = format::Method::Tpe3;
            format::parseMethod(o->method, method);
            options.channel = compress::paperChannelOptions(method);
            options.best = o->method == "best";
            options.channel.refine = o->refine;
            options.channel.doubleSearch = o->doubleSearch;
            options.channel.factorDc = o->dc == "factored";
            options.channel.fewerBits = o->bits == "auto";
            options.channel.entropyCoded = o->zstd;
            options.colourSpace = o->colour == "lumchroma" ? format::ColourSpace::LumChroma : format::ColourSpace::Rgb;
            options.channel.missing = o->missing == "weighted" ? compress::MissingMode::Weighted : compress::MissingMode::Dc;
            options.channel.rule.maxTerms = o->maxTerms;
            if (rss->count()) options.channel.rule.rssPerTexture = o->rssPerTexture;
            if (eps->count()) {
              options.channel.rule.rssPerTexture.reset();
              options.channel.rule.eps = o->eps;
            }
            options.threads = o->threads;
            // Under mpirun every rank compresses its share and rank 0 alone merges, writes and reports.
            std::optional<cluster::MpiSession> mpi;
            if (cluster::launchedByMpi()) mpi.emplace();
            format::DatabaseReader db = format::DatabaseReader::open(o->database).take();
            const size_t ranks = mpi ? size_t(mpi->size()) : 1, rank = mpi ? size_t(mpi->rank()) : 0;
            format::Model model;
            compress::CompressTimings timings;
            {
              // Rank 0's bar counts its own share; the other ranks draw none.
              const size_t share = (db.info().polygonCount() + ranks - 1 - rank) / ranks;
              std::optional<Progress> progress;
              if (rank == 0) progress.emplace("compress", share);
              const auto onPolygon = [&] {
                if (progress) progress->advance();
                faultPoint("polygon");
              };
              if (mpi) {
                std::optional<format::Model> merged = cluster::compressAcrossRanks(*mpi, db, options, onPolygon, &timings);
                if (!merged) return;
                model = std::move(*merged);
              } else {
                model = compress::compressDatabase(db, options, onPolygon, &timings);
              }
            }
            model.entropyCoded = o->zstd;
            format::writeModel(o->output, model);
            size_t terms = 0, unmet = 0, switched = 0, nonConverged = 0;
            for (const format::ModelChannel& t : model.tensors) {
              nonConverged += t.nonConverged;
              terms += t.method == format::Method::Tucker ? t.tucker.ranks[0] : t.terms.terms();
              unmet += t.residualSquared > t.targetSquared ? 1 : 0;
              switched += !options.best && t.method != method ? 1 : 0;
            }
            size_t alphaTensors = 0, alphaTerms = 0;
            for (size_t p = 0; p < model.polygonCount(); ++p)
              if (const format::ModelChannel* a = model.alphaChannel(p)) {
                ++alphaTensors;
                alphaTerms += a->terms.terms();
                unmet += a->residualSquared > a->targetSquared ? 1 : 0;
                nonConverged += a->nonConverged;
              }
            const std::string alpha =
                alphaTensors ? ", alpha on " + std::to_string(alphaTensors) + " polygons (" +
                                   std::to_string(double(alphaTerms) / double(alphaTensors)).substr(0, 5) + " terms)"
                             : "";
            const std::string switchedNote =
                switched ? ", " + std::to_string(switched) + " tensors switched method at the --max-terms cap" : "";
            std::printf("%s: %zu polygons x %u channels, %s, %.2f terms per tensor%s%s%s\n", o->output.c_str(),
                        model.polygonCount(), model.channels, o->method.c_str(),
                        double(terms) / double(model.tensors.size()), alpha.c_str(), switchedNote.c_str(),
                        unmet ? (", " + std::to_string(unmet) + " tensors stopped by --max-terms").c_str() : "");
            // Counted where the tensors were compressed: across ranks each rank's own count stays with it.
            if (nonConverged && !mpi) std::printf("%zu power searches stopped at the iteration cap without converging\n", nonConverged);
            // Timings are this run's report; the model's bytes depend only on the database and the options.
            double cpu = 0;
            for (double s : timings.polygonCpuSeconds) cpu += s;
            std::printf("time: %.2f s wall, %.2f s CPU, %.2f ms CPU per channel tensor%s\n", timings.wallSeconds, cpu,
                        1000.0 * cpu / double(model.tensors.size()),
                        ranks > 1 ? (", " + std::to_string(ranks) + " MPI ranks").c_str() : "");
          }};
}

} // namespace btfx::cli
