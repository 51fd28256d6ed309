#pragma once
// The report's plots, drawn by gnuplot (Debian's gnuplot-nox, its pngcairo terminal) from data files and
// scripts written beside them in REPORT/plots/, so a user can restyle a plot and run `gnuplot NAME.gp`:
//   rate_distortion.png  rendered PSNR against the raw database (captured conditions) against bytes per
//                        polygon, one curve per method;
//   rate_tensor.png      tensor error |R|/|A| against bytes per polygon and channel, one curve per method,
//                        the paper's Table 2 points marked;
//   frame_error.png      PSNR against the truth against ms per frame (1280x720), one curve per path, the
//                        terms kept as labels;
//   compress_time.png    compression CPU time per polygon against rendered PSNR, one curve per method.
#include <filesystem>
#include <string>
#include <vector>

namespace btfx::bench {

struct Report;

// Writes the plots; returns their paths relative to `dir`. gnuplot missing or failing is a runtime error
// that names the script.
std::vector<std::string> drawReportPlots(const Report& report, const std::filesystem::path& dir);

// Runs gnuplot on a script (exposed for tests): a runtime error naming the script unless it exits 0.
void runGnuplot(const std::filesystem::path& script);

} // namespace btfx::bench
