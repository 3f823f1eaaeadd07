// Implementation of velocity_field.hpp.
#include "validation/velocity_field.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace wcbsmpm::validation {
namespace {

struct BinMean {
  double vx = 0.0, vy = 0.0;
  int n = 0;
};

std::map<std::pair<long, long>, BinMean> bin(const Snapshot& s, double bin_m) {
  std::map<std::pair<long, long>, BinMean> bins;
  for (std::size_t p = 0; p < s.x.size(); ++p) {
    auto& b = bins[{static_cast<long>(std::floor(s.x[p] / bin_m)), static_cast<long>(std::floor(s.y[p] / bin_m))}];
    b.vx += s.vx[p];
    b.vy += s.vy[p];
    ++b.n;
  }
  for (auto& [key, b] : bins) {
    b.vx /= b.n;
    b.vy /= b.n;
  }
  return bins;
}

}  // namespace

VelocityFieldDifference compare_velocity_fields(const Snapshot& a, const Snapshot& b, double bin_m) {
  if (!(bin_m > 0.0)) throw std::invalid_argument("compare_velocity_fields: bin size must be > 0");
  const auto ba = bin(a, bin_m), bb = bin(b, bin_m);
  VelocityFieldDifference d;
  d.n_bins_a = ba.size();
  d.n_bins_b = bb.size();
  double diff2 = 0.0, norm2 = 0.0;
  for (const auto& [key, va] : ba) {
    const auto it = bb.find(key);
    if (it == bb.end()) continue;
    const BinMean& vb = it->second;
    diff2 += (va.vx - vb.vx) * (va.vx - vb.vx) + (va.vy - vb.vy) * (va.vy - vb.vy);
    norm2 += 0.5 * (va.vx * va.vx + va.vy * va.vy + vb.vx * vb.vx + vb.vy * vb.vy);
    ++d.n_common_bins;
  }
  if (d.n_common_bins > 0 && norm2 > 0.0) d.relative_rms = std::sqrt(diff2 / norm2);
  return d;
}

}  // namespace wcbsmpm::validation
