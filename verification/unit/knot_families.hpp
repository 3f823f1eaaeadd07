// The knot vectors the basis-property tests run on, and the sample points on them.
#pragma once

#include "wcbsmpm/knot_vector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace wcbsmpm::verification {

/// One knot vector of a test family, with the facts the tests need.
struct KnotFamily {
  std::string name;
  std::vector<double> knots;
  int order;
  bool clamped;          ///< end knots repeated q+1 times
  double shortest_span;  ///< smallest non-empty span length h_min
  double longest_span;   ///< largest span length h_max
  double scale;          ///< max(|a|, |b|) of the range [a, b] (for abscissa round-off)
};

/// Fixed seed of every random choice in the unit tests (printed by SCOPED_TRACE on failure).
inline constexpr std::uint64_t unit_test_seed = 20230917;

namespace detail {
inline KnotFamily finish(std::string name, std::vector<double> knots, int order, bool clamped) {
  double h_min = 1e300, h_max = 0.0;
  for (std::size_t j = static_cast<std::size_t>(order); j + 1 < knots.size() - static_cast<std::size_t>(order); ++j) {
    const double h = knots[j + 1] - knots[j];
    if (h > 0.0) h_min = std::min(h_min, h), h_max = std::max(h_max, h);
  }
  const double a = knots[static_cast<std::size_t>(order)],
               b = knots[knots.size() - 1 - static_cast<std::size_t>(order)];
  return {std::move(name), std::move(knots), order, clamped, h_min, h_max, std::max(std::abs(a), std::abs(b))};
}
}  // namespace detail

/// The solver's vector: open (clamped) uniform over [0, L], N cells (SPEC §2.1).
inline KnotFamily open_uniform_family(int q, double length = 1.61, int n_cells = 7) {
  return detail::finish("open uniform (clamped)", KnotVector::open_uniform(length, n_cells, q).knots(), q, true);
}

/// Uniform, not clamped: ξ_j = x0 + j·h for every knot, so every function is
/// a translate of one B-spline; the range is [ξ_q, ξ_n].
inline KnotFamily uniform_family(int q, double x0 = -0.35, double h = 0.23, int n_cells = 7) {
  std::vector<double> knots;
  for (int j = 0; j < n_cells + 2 * q + 1; ++j) knots.push_back(x0 + j * h);
  return detail::finish("uniform (unclamped)", std::move(knots), q, false);
}

/// Clamped, non-uniform: interior spans of random length in [0.5, 1.5]·h, so
/// neighbouring spans differ by up to a factor 3 (fixed seed).
inline KnotFamily nonuniform_clamped_family(int q, double h = 0.2, int n_cells = 8) {
  std::mt19937_64 rng(unit_test_seed + static_cast<std::uint64_t>(q));
  std::uniform_real_distribution<double> span(0.5 * h, 1.5 * h);
  std::vector<double> knots(static_cast<std::size_t>(q), 0.0);
  double x = 0.0;
  knots.push_back(x);
  for (int c = 0; c < n_cells; ++c) knots.push_back(x += span(rng));
  for (int j = 0; j < q; ++j) knots.push_back(x);
  return detail::finish("non-uniform clamped", std::move(knots), q, true);
}

/// Clamped and symmetric about the middle of the range, non-uniform: the
/// first half of the spans random, the second half their mirror image.
inline KnotFamily symmetric_nonuniform_family(int q, double h = 0.2, int half_cells = 4) {
  std::mt19937_64 rng(unit_test_seed + 100 + static_cast<std::uint64_t>(q));
  std::uniform_real_distribution<double> span(0.5 * h, 1.5 * h);
  std::vector<double> spans;
  for (int c = 0; c < half_cells; ++c) spans.push_back(span(rng));
  std::vector<double> all = spans;
  all.insert(all.end(), spans.rbegin(), spans.rend());
  std::vector<double> interior{0.0};
  for (const double s : all) interior.push_back(interior.back() + s);
  // Mirror exactly: ξ_j + ξ_{m−j} = L with L the last knot, in floating point.
  const double L = interior.back();
  const std::size_t m = interior.size() - 1;
  for (std::size_t j = 0; j <= m / 2; ++j) interior[m - j] = L - interior[j];
  std::vector<double> knots(static_cast<std::size_t>(q), 0.0);
  knots.insert(knots.end(), interior.begin(), interior.end());
  for (int j = 0; j < q; ++j) knots.push_back(L);
  return detail::finish("symmetric non-uniform clamped", std::move(knots), q, true);
}

/// Clamped uniform with one interior knot of multiplicity 2: continuity drops
/// to C^(q−2) there (C^(−1), a jump of the value, for q = 1).
inline KnotFamily repeated_knot_family(int q, double length = 1.2, int n_cells = 6) {
  std::vector<double> knots = KnotVector::open_uniform(length, n_cells, q).knots();
  const auto middle = static_cast<std::size_t>(q + n_cells / 2);
  knots.insert(knots.begin() + static_cast<std::ptrdiff_t>(middle), knots[middle]);
  return detail::finish("clamped with a double interior knot", std::move(knots), q, true);
}

/// The families every basis property is checked on.
inline std::vector<KnotFamily> all_families(int q) {
  return {open_uniform_family(q), uniform_family(q), nonuniform_clamped_family(q), symmetric_nonuniform_family(q),
          repeated_knot_family(q)};
}

/// Sample points of the range [ξ_q, ξ_n]: every distinct knot in it, dense
/// points in the q spans next to each end (where clamped bases differ from
/// the interior ones), and n_random fixed-seed random points.
inline std::vector<double> sample_points(const KnotFamily& family, int n_random = 200) {
  const KnotVector kv(family.knots, family.order);
  const double a = kv.front(), b = kv.back();
  std::vector<double> x;
  for (int j = family.order; j <= kv.n_basis(); ++j)
    if (x.empty() || kv.knot(j) != x.back()) x.push_back(kv.knot(j));
  const int n_edge = 16;
  const double edge = family.order * family.shortest_span;
  for (int i = 1; i < n_edge; ++i) {
    x.push_back(a + edge * i / n_edge);
    x.push_back(b - edge * i / n_edge);
  }
  std::mt19937_64 rng(unit_test_seed + 7 * static_cast<std::uint64_t>(family.order));
  std::uniform_real_distribution<double> u(a, b);
  for (int i = 0; i < n_random; ++i) x.push_back(u(rng));
  return x;
}

}  // namespace wcbsmpm::verification
