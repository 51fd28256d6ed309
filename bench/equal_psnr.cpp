#include "bench/equal_psnr.h"

#include <algorithm>
#include <cmath>

namespace btfx::bench {

std::optional<EqualPsnrRatio> smallerAtEqualPsnr(const std::vector<ReportCompression>& rows, const std::string& method,
                                                 const std::string& reference, double threshold) {
  const ReportCompression* ref = nullptr;
  std::vector<const ReportCompression*> points;
  for (const ReportCompression& r : rows) {
    if (!r.sweep || !std::isfinite(r.psnrVsDatabase) || r.bytesPerPolygon <= 0) continue;
    if (r.method == reference && r.threshold == threshold) ref = &r;
    if (r.method == method) points.push_back(&r);
  }
  if (!ref || points.empty()) return std::nullopt;
  std::sort(points.begin(), points.end(), [](const auto* a, const auto* b) { return a->psnrVsDatabase < b->psnrVsDatabase; });
  const double psnr = ref->psnrVsDatabase;
  if (psnr < points.front()->psnrVsDatabase) return EqualPsnrRatio{ref->bytesPerPolygon / points.front()->bytesPerPolygon, true};
  for (size_t i = 1; i < points.size(); ++i) {
    const ReportCompression &a = *points[i - 1], &b = *points[i];
    if (psnr > b.psnrVsDatabase || b.psnrVsDatabase <= a.psnrVsDatabase) continue;
    const double f = (psnr - a.psnrVsDatabase) / (b.psnrVsDatabase - a.psnrVsDatabase);
    const double bytes = std::exp(std::log(a.bytesPerPolygon) + f * (std::log(b.bytesPerPolygon) - std::log(a.bytesPerPolygon)));
    return EqualPsnrRatio{ref->bytesPerPolygon / bytes, false};
  }
  if (psnr == points.back()->psnrVsDatabase) return EqualPsnrRatio{ref->bytesPerPolygon / points.back()->bytesPerPolygon, false};
  return std::nullopt;
}

} // namespace btfx::bench
