// The report's tables as Markdown and CSV, and the check that a written report is complete.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "bench/equal_psnr.h"
#include "bench/report.h"
#include "engine/render/btf_model_pass.h"

namespace btfx::bench {
namespace fs = std::filesystem;
namespace {

// A number for a table: fixed decimals; a PSNR of identical images (infinite) is written as 100.
std::string num(double v, int decimals = 2) {
  if (std::isinf(v) && v > 0) v = 100;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}
std::string str(size_t v) { return std::to_string(v); }

using Row = std::vector<std::string>;

std::string markdownTable(const Row& header, const std::vector<Row>& rows) {
  std::string out = "|";
  for (const std::string& h : header) out += " " + h + " |";
  out += "\n|";
  for (size_t i = 0; i < header.size(); ++i) out += i == 0 ? " --- |" : " ---: |";
  out += "\n";
  for (const Row& r : rows) {
    out += "|";
    for (const std::string& c : r) out += " " + c + " |";
    out += "\n";
  }
  return out + "\n";
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csvTable(const Row& header, const std::vector<Row>& rows) {
  std::string out;
  const auto line = [&](const Row& cells) {
    for (size_t i = 0; i < cells.size(); ++i) {
      if (i) out += ',';
      out += csvCell(cells[i]);
    }
    out += '\n';
  };
  line(header);
  for (const Row& r : rows) line(r);
  return out;
}

// Each table once, as rows of cells, for both forms.
struct Table {
  Row header;
  std::vector<Row> rows;
};

Table compressionTable(const Report& r) {
  Table t{{"method", "polygon_set", "threshold", "rss_per_texture", "polygons", "terms_per_tensor", "bytes_per_polygon", "model_bytes",
           "database_to_model", "cpu_ms_per_polygon", "wall_s", "terms_per_s_per_core", "non_converged", "unmet",
           "approximation_rate", "residual_to_target", "psnr_vs_database_db", "ssim_vs_database", "psnr_vs_truth_db"},
          {}};
  for (const ReportCompression& c : r.compression)
    t.rows.push_back({c.method, c.sweep ? "sweep" : "all", num(c.threshold, 3), num(c.rssPerTexture, 2), str(c.polygons), num(c.terms, 2),
                      num(c.bytesPerPolygon, 0), num(c.modelBytes, 0), num(c.ratioToDatabase, 1), num(c.cpuMsPerPolygon, 2),
                      num(c.wallSeconds, 1), num(c.termsPerSecondPerCore, 0), str(c.nonConverged), str(c.unmet),
                      num(c.approximationRate, 4), num(c.residualToTarget, 3), num(c.psnrVsDatabase),
                      num(c.ssimVsDatabase, 4), num(c.psnrVsTruth)});
  return t;
}

Table timingTable(const Report& r) {
  Table t{{"method", "path", "size", "camera", "repeats", "median_ms", "min_ms", "max_ms", "p90_ms", "plan_ms", "gpu_ms",
           "gpu_decode_ms", "gpu_draw_ms", "decode_mtexels_per_s", "gpu_mib"},
          {}};
  for (const ReportRenderTiming& x : r.timings)
    t.rows.push_back({x.method, x.path, std::to_string(x.width) + "x" + std::to_string(x.height), x.camera, str(x.repeats),
                      num(x.medianMs), num(x.minMs), num(x.maxMs), num(x.p90Ms), num(x.planMs), num(x.gpuMs),
                      num(x.decodeGpuMs), num(x.drawGpuMs),
                      x.path == "decode" ? num(1e-6 * x.texelsPerSecond, 1) : "-", num(x.gpuMiB, 1)});
  return t;
}

Table errorTable(const Report& r) {
  Table t{{"drawn", "path", "group", "frames", "psnr_vs_truth_db", "ssim_vs_truth", "psnr_vs_database_db", "ssim_vs_database",
           "psnr_vs_photographs_db"},
          {}};
  for (const ReportRenderError& e : r.errors) {
    const bool db = e.method == "database";
    t.rows.push_back({e.method, e.path, fidelityGroupName(e.group), str(e.frames), num(e.psnrTruth), num(e.ssimTruth, 4),
                      db ? "-" : num(e.psnrDatabase), db ? "-" : num(e.ssimDatabase, 4),
                      e.group == FidelityGroup::HeldBack ? num(e.psnrPhotograph) : "-"});
  }
  return t;
}

Table termsTable(const Report& r) {
  Table t{{"path", "cap", "terms_per_tensor", "still_ms_1280x720", "psnr_vs_truth_db"}, {}};
  for (const ReportTermsPoint& p : r.terms)
    t.rows.push_back({p.path, p.cap ? str(p.cap) : "all", num(p.terms, 2), num(p.ms), num(p.psnr)});
  return t;
}

Table acquisitionTable(const Report& r) {
  Table t{{"image_size", "images", "missing_images", "polygons", "scan", "hull_chamfer_percent", "mesh_chamfer_percent",
           "texture_rms_codes", "missing_texture_percent", "seconds", "cpu_seconds", "peak_mib"},
          {}};
  for (const ReportAcquisition& a : r.acquisitions)
    t.rows.push_back({str(size_t(a.imageSize)), str(a.images), str(a.missingImages), str(a.polygons), a.scan ? "yes" : "no",
                      num(a.hullChamferPercent, 3), num(a.meshChamferPercent, 3), num(a.textureRmsCodes),
                      num(100 * a.missingFraction, 1), num(a.seconds, 1), num(a.cpuSeconds, 1), num(a.peakMiB, 0)});
  return t;
}

Table stagesTable(const Report& r) {
  Table t{{"image_size", "stage", "seconds", "cpu_seconds", "peak_mib"}, {}};
  for (const ReportAcquisition& a : r.acquisitions)
    for (const acquire::StageMeasure& s : a.stages)
      t.rows.push_back({str(size_t(a.imageSize)), s.name, num(s.seconds, 2), num(s.cpuSeconds, 2),
                        num(s.peakMiB, 0) + (s.peakExact ? "" : " (process peak)")});
  return t;
}

std::string md(const Table& t) { return markdownTable(t.header, t.rows); }

// Each method's size against svd's at svd's own PSNR (equal_psnr.h), one column per svd sweep point; empty
// without svd's sweep rows.
std::string equalPsnrSection(const Report& r) {
  std::vector<const ReportCompression*> reference;
  std::vector<std::string> methods;
  for (const ReportCompression& c : r.compression) {
    if (!c.sweep) continue;
    if (c.method == "svd") reference.push_back(&c);
    else if (std::find(methods.begin(), methods.end(), c.method) == methods.end()) methods.push_back(c.method);
  }
  if (reference.empty() || methods.empty()) return {};
  Row header{"method"};
  for (const ReportCompression* ref : reference)
    header.push_back("at svd's x" + num(ref->threshold, 3) + " (" + num(ref->psnrVsDatabase) + " dB)");
  std::vector<Row> rows;
  for (const std::string& m : methods) {
    Row row{m};
    for (const ReportCompression* ref : reference) {
      const std::optional<EqualPsnrRatio> e = smallerAtEqualPsnr(r.compression, m, "svd", ref->threshold);
      row.push_back(!e ? "-" : (e->atLeast ? ">= " : "") + num(e->ratio) + "x");
    }
    rows.push_back(row);
  }
  return "### At equal image error\n\nHow many times smaller than svd each method's sweep is at svd's own PSNR against the "
         "raw database: its bytes per polygon interpolated log-linearly between the two sweep points that bracket that PSNR "
         "(`bench/equal_psnr.h`); \">=\" where even its loosest point renders above it (a lower bound), \"-\" where its "
         "tightest point renders below it.\n\n" +
         markdownTable(header, rows);
}
std::string csv(const Table& t) { return csvTable(t.header, t.rows); }

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cells.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else cells.back() += c;
    } else if (c == '"') quoted = true;
    else if (c == ',') cells.emplace_back();
    else cells.back() += c;
  }
  return cells;
}

bool notANumber(std::string cell) {
  for (char& c : cell) c = char(std::tolower(static_cast<unsigned char>(c)));
  return cell.find("nan") != std::string::npos || cell.find("inf") != std::string::npos;
}

} // namespace

std::string reportCompressionCsv(const Report& r) { return csv(compressionTable(r)); }
std::string reportTimingCsv(const Report& r) { return csv(timingTable(r)); }
std::string reportErrorCsv(const Report& r) { return csv(errorTable(r)); }
std::string reportTermsCsv(const Report& r) { return csv(termsTable(r)); }
std::string reportAcquisitionCsv(const Report& r) { return csv(acquisitionTable(r)); }
std::string reportAcquisitionStagesCsv(const Report& r) { return csv(stagesTable(r)); }

const std::vector<std::string>& reportFiles() {
  static const std::vector<std::string> files = {
      "report.md",          "compression.csv",          "rendering.csv",          "render_error.csv",
      "terms.csv",          "acquisition.csv",          "acquisition_stages.csv", "plots/rate_distortion.png",
      "plots/rate_tensor.png", "plots/compress_time.png", "plots/frame_error.png"};
  return files;
}

std::string formatReportMarkdown(const Report& r) {
  const ReportOptions& o = r.options;
  std::ostringstream s;
  s << "# btfx bench report\n\n";
  s << "- Object: " << r.object << "; capture `" << r.capture.filename().string() << "`, " << r.databasePolygons
    << " polygons acquired";
  if (!r.acquisitions.empty()) s << " from " << r.acquisitions.front().imageSize << "-pixel images";
  s << "; raw database " << num(double(r.databaseBytes) / double(1 << 20), 1) << " MiB.\n";
  s << "- " << (o.quick ? "Quick run (`--quick`): the small rig, small images and few frames; a smoke check, not figures to quote."
                        : "Full run.")
    << " Device: " << r.deviceName << ". The whole report took " << num(r.seconds / 60, 1) << " min.\n";
  s << "- Held back: " << r.heldBackViews.size() << " of the truth's " << r.heldBackViews.size() + r.keptViews.size()
    << " lattice views had their slots left out of acquisition (the database and every model never saw them): ";
  for (size_t i = 0; i < r.heldBackViews.size(); ++i) s << (i ? ", " : "") << r.heldBackViews[i];
  s << ". The others (";
  for (size_t i = 0; i < r.keptViews.size(); ++i) s << (i ? ", " : "") << r.keptViews[i];
  s << ") are the captured conditions.\n";
  s << "- Image error is PSNR and SSIM of 8-bit sRGB over the true object mask, each render composited over the true "
       "backdrop (`btfx bench fidelity`'s measure). Timings are medians over "
    << o.repeats << " repeats (min and max beside), the methods interleaved; this machine is shared, so compare within a run.\n\n";

  s << "## Compression: rate against distortion\n\n";
  s << "Each method at stopping-rule thresholds given as multiples of the paper's squared-error target (RSS 15 per "
       "texture, `threshold` 1), on the sweep's " << r.sweepPolygons << " polygons (`polygon_set` sweep: every "
       << (r.sweepPolygons ? r.databasePolygons / r.sweepPolygons : 0) << "th polygon of the mesh, as a raw database of just those); "
       "the rows `all` are every polygon at the paper's threshold, the models the rendering tables draw. "
       "`psnr_vs_database` compares the model's render with the raw database's (of the same polygons) at the captured "
       "conditions over the true object's pixels those polygons cover, so it measures compression alone; `psnr_vs_truth` "
       "is the same renders against the truth. Bytes are "
       "the stored factors, scales and DC of every channel and alpha; `database_to_model` is the file sizes' ratio. "
       "`approximation_rate` is sqrt(sum |R|^2 / sum |A|^2) over the colour tensors.\n\n";
  s << md(compressionTable(r));
  s << equalPsnrSection(r);
  s << "![Rate against distortion](plots/rate_distortion.png)\n\n![Tensor error against size](plots/rate_tensor.png)\n\n"
       "![Compression time against error](plots/compress_time.png)\n\n";

  s << "## Rendering\n\n### Speed\n\n";
  s << "Every model at the paper's threshold, `btfx bench render`'s rows: a still and a moving camera (2 degrees a frame), "
    << o.frames << " timed frames each on the decode path and " << o.factoredFrames
    << " on the factored path (its frames take up to seconds). `plan_ms` is the CPU's planning and recording, `gpu_ms` submission to completion, "
       "and of that `gpu_decode_ms` and `gpu_draw_ms` are the decode's dispatches and the draw by the GPU's timestamps (the "
       "factored path decodes inside its draw). `decode_mtexels_per_s`: texels decoded per second in the row's cold first "
       "frame.\n\n";
  s << md(timingTable(r));
  s << "### Image error\n\n";
  s << "Groups: captured (lattice slots in the database), held back (lattice slots left out: interpolation at a condition "
       "a photograph shows; `psnr_vs_photographs` compares with the capture's own noisy images there), view off, light "
       "off, both off (off the lattice). `database` is the raw database drawn by the same engine.\n\n";
  s << md(errorTable(r));
  s << "### Frame time against error\n\n";
  s << "tpe3 at the paper's threshold cut to K terms per tensor (what a looser rule gives), 1280x720, still camera; PSNR "
       "against the truth over the lattice views (captured and held back).\n\n";
  s << md(termsTable(r));
  s << "![Frame time against error](plots/frame_error.png)\n\n";

  s << "## Acquisition\n\n";
  s << "Chamfer distances are percent of the true mesh's radius (the hull alone, and the final mesh: the aligned scan where "
       "the capture has one); texture RMS in 8-bit codes over the probe polygons' captured textures against the true material.\n\n";
  s << md(acquisitionTable(r));
  s << md(stagesTable(r));

  s << "## How to make it again\n\n    btfx bench report -o REPORT            # the default-rig post box (about 20 minutes on 2 quiet cores; --methods, --sweep-polygons, --repeats shorten it)\n"
       "    btfx bench report --quick -o REPORT    # the smoke run CI makes\n"
       "    btfx bench report --capture DIR -o REPORT   # a capture of your own, with DIR-truth beside it\n\n"
       "The CSV files hold every table; `plots/NAME.gp` redraws a plot (`cd plots && gnuplot NAME.gp`).\n";
  return s.str();
}

std::vector<std::string> checkReport(const fs::path& dir) {
  std::vector<std::string> problems;
  for (const std::string& name : reportFiles()) {
    const fs::path p = dir / name;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec) || fs::file_size(p, ec) == 0) {
      problems.push_back(name + ": missing or empty");
      continue;
    }
    std::ifstream in(p, std::ios::binary);
    if (p.extension() == ".png") {
      char sig[8] = {};
      in.read(sig, 8);
      if (std::string(sig, 8) != "\x89PNG\r\n\x1a\n") problems.push_back(name + ": not a PNG file");
    } else if (p.extension() == ".csv") {
      std::string line;
      std::getline(in, line);
      const size_t columns = splitCsvLine(line).size();
      size_t rows = 0;
      while (std::getline(in, line)) {
        ++rows;
        const std::vector<std::string> cells = splitCsvLine(line);
        if (cells.size() != columns)
          problems.push_back(name + ": row " + std::to_string(rows) + " has " + std::to_string(cells.size()) + " cells, the header " +
                             std::to_string(columns));
        for (size_t c = 0; c < cells.size(); ++c)
          if (cells[c].empty() || notANumber(cells[c]))
            problems.push_back(name + ": row " + std::to_string(rows) + " column " + std::to_string(c + 1) + " is '" + cells[c] + "'");
      }
      if (rows == 0) problems.push_back(name + ": no data rows");
    } else {
      std::stringstream text;
      text << in.rdbuf();
      const std::string md = text.str();
      for (size_t at = md.find("](plots/"); at != std::string::npos; at = md.find("](plots/", at + 1)) {
        const size_t end = md.find(')', at);
        const std::string png = md.substr(at + 2, end - at - 2);
        if (!fs::is_regular_file(dir / png)) problems.push_back(name + ": shows " + png + ", which is not there");
      }
      std::istringstream lines(md);
      std::string line;
      size_t n = 0;
      while (std::getline(lines, line)) {
        ++n;
        if (line.rfind("|", 0) != 0) continue;
        if (line.find("|  |") != std::string::npos || line.find("||") != std::string::npos || notANumber(line))
          problems.push_back(name + ": line " + std::to_string(n) + " has an empty or non-finite cell");
      }
    }
  }
  return problems;
}

} // namespace btfx::bench
