#include "bench/report_plots.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>

#include "base/atomic_file.h"
#include "base/error.h"
#include "bench/report.h"

extern char** environ;

namespace btfx::bench {
namespace fs = std::filesystem;
namespace {


// One curve of points, written as a block of a gnuplot data file (blocks are selected by `index`).
struct Curve {
  std::string title;
  std::vector<std::array<double, 2>> points;
  std::vector<std::string> labels; // empty, or one per point
};

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

struct Axes {
  std::string title, x, y;
  bool logX = false, logY = false;
};

// NAME.dat and NAME.gp in dir, then NAME.png drawn from them. `extra` is plotted last (gnuplot plot
// clauses, e.g. marked reference points).
std::string plot(const fs::path& dir, const std::string& name, const Axes& axes, const std::vector<Curve>& curves,
                 const std::string& extraData = {}, const std::string& extraClause = {}, const std::string& preamble = {}) {
  std::string data = "# " + axes.title + ": " + axes.x + " | " + axes.y + "\n";
  std::string clauses;
  size_t index = 0;
  for (const Curve& c : curves) {
    if (c.points.empty()) continue;
    data += "# " + c.title + "\n";
    for (size_t i = 0; i < c.points.size(); ++i) {
      char line[160];
      std::snprintf(line, sizeof line, "%.9g %.9g %s\n", c.points[i][0], c.points[i][1],
                    c.labels.empty() ? "-" : quoted(c.labels[i]).c_str());
      data += line;
    }
    data += "\n\n";
    clauses += std::string(clauses.empty() ? "" : ", \\\n     ") + "'" + name + ".dat' index " + std::to_string(index) +
               " using 1:2 with linespoints title " + quoted(c.title);
    if (!c.labels.empty())
      clauses += ", \\\n     '" + name + ".dat' index " + std::to_string(index) +
                 " using 1:2:3 with labels offset 0.8,0.6 font ',8' notitle";
    ++index;
  }
  if (!extraData.empty()) {
    writeTextAtomic(dir / (name + "-marks.dat"), extraData);
    clauses += ", \\\n     " + extraClause;
  }
  writeTextAtomic(dir / (name + ".dat"), data);
  std::string gp = "# btfx bench report: " + axes.title + "\n# Run in this folder: gnuplot " + name + ".gp\n";
  gp += "set terminal pngcairo size 960,640 enhanced font 'sans,11'\n";
  gp += "set output '" + name + ".png'\n";
  gp += "set title " + quoted(axes.title) + "\n";
  gp += "set xlabel " + quoted(axes.x) + "\nset ylabel " + quoted(axes.y) + "\n";
  gp += "set grid\nset key outside right top box\n";
  if (axes.logX) gp += "set logscale x\n";
  if (axes.logY) gp += "set logscale y\n";
  gp += "set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05\n" + preamble;
  gp += "plot " + clauses + "\n";
  writeTextAtomic(dir / (name + ".gp"), gp);
  runGnuplot(dir / (name + ".gp"));
  return name + ".png";
}

} // namespace

void runGnuplot(const fs::path& script) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string folder = script.parent_path().empty() ? "." : script.parent_path().string();
  posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
  std::string program = "gnuplot", file = script.filename().string();
  char* argv[] = {program.data(), file.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw Failure(Error{ErrorKind::Runtime, script.string(), {},
                        std::string("cannot run gnuplot (setup.sh installs gnuplot-nox): ") + std::strerror(spawned)});
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw Failure(Error{ErrorKind::Runtime, script.string(), {}, "waiting for gnuplot failed"});
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Failure(Error{ErrorKind::Runtime, script.string(), {},
                        "gnuplot failed (exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")"});
}

std::vector<std::string> drawReportPlots(const Report& r, const fs::path& out) {
  const fs::path dir = out / "plots";
  fs::create_directories(dir);
  std::vector<std::string> files;
  const auto add = [&](const std::string& png) { files.push_back("plots/" + png); };

  // Rate against distortion, rendered and tensor.
  std::map<std::string, Curve> rendered, tensor, time;
  std::vector<std::string> order;
  for (const ReportCompression& c : r.compression) {
    if (!c.sweep) continue;
    if (!tensor.count(c.method)) order.push_back(c.method);
    Curve& t = tensor[c.method];
    t.title = c.method;
    t.points.push_back({c.bytesPerPolygon / 3.0, c.approximationRate});
    Curve& d = rendered[c.method];
    d.title = c.method;
    d.points.push_back({c.bytesPerPolygon, c.psnrVsDatabase});
    Curve& s = time[c.method];
    s.title = c.method;
    s.points.push_back({c.psnrVsDatabase, c.cpuMsPerPolygon});
  }
  const auto curves = [&](std::map<std::string, Curve>& m) {
    std::vector<Curve> v;
    for (const std::string& name : order)
      if (m.count(name)) {
        std::sort(m[name].points.begin(), m[name].points.end());
        v.push_back(m[name]);
      }
    return v;
  };
  add(plot(dir, "rate_distortion",
           {"Rate against distortion: compression alone (the sweep's polygons, captured conditions, against the raw database's render)",
            "stored bytes per polygon (all channels)", "PSNR against the raw database (dB)", true, false},
           curves(rendered)));
  // The paper's Table 2 (per colour channel, 2-byte numbers, approximation rate about 0.01).
  const std::string paper = "46703 0.01\n19107 0.01\n21072 0.01\n";
  const std::string paperLabels = "set label 'paper SVD' at 46703,0.01 offset 1,-1.2 left font ',9'\n"
                                  "set label 'paper 3D TPE' at 19107,0.01 offset -1,-1.2 right font ',9'\n"
                                  "set label 'paper 4D TPE' at 21072,0.01 offset 0,1.2 center font ',9'\n";
  add(plot(dir, "rate_tensor",
           {"Tensor error against size per channel (the paper's Table 2 points marked)", "stored bytes per polygon and colour channel",
            "|R| / |A|", true, true},
           curves(tensor), paper, "'rate_tensor-marks.dat' using 1:2 with points pt 7 ps 2 lc rgb 'black' title \"paper Table 2 (|R|/|A| about 0.01)\"",
           paperLabels));
  add(plot(dir, "compress_time",
           {"Compression time against error", "PSNR against the raw database, captured conditions (dB)",
            "CPU ms per polygon (one core)", false, true},
           curves(time)));

  // Frame time against error as terms are cut.
  std::map<std::string, Curve> paths;
  std::vector<std::string> pathOrder;
  for (const ReportTermsPoint& p : r.terms) {
    if (!paths.count(p.path)) pathOrder.push_back(p.path);
    Curve& c = paths[p.path];
    c.title = p.path + " path";
    c.points.push_back({p.ms, p.psnr});
    char label[32];
    std::snprintf(label, sizeof label, "K=%.3g", p.terms);
    c.labels.push_back(label);
  }
  std::vector<Curve> frame;
  for (const std::string& p : pathOrder) frame.push_back(paths[p]);
  add(plot(dir, "frame_error",
           {"Frame time against error (tpe3 cut to K terms per tensor, 1280x720, still camera)", "ms per frame (median)",
            "PSNR against the truth, lattice views (dB)", true, false},
           frame));
  return files;
}

} // namespace btfx::bench
