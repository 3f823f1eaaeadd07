// Implementation of claims.hpp: one function per claim, each a list of checks made of comparisons with
// uncertainties (verdict.hpp).
#include "validation/claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "validation/tolerances.hpp"
#include "validation/velocity_field.hpp"

namespace wcbsmpm::validation {
namespace {

using nlohmann::json;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// One run in the ledger: its data, metrics and series.
struct Entry {
  const RunData* run = nullptr;
  const RunMetrics* metrics = nullptr;
  std::string series;
  bool native = true;
  bool states_order = true;
  int order = 0;
};

/// The runs in their refinement series grouped by Δ (rounded to 1e-9 m): by series (C1, C2), and the series that
/// state a B-spline order by that order (C3–C7).
struct Ledger {
  std::map<long long, std::map<std::string, Entry>> series_by_cell;
  std::map<long long, std::map<int, Entry>> by_cell;
  /// Some series states a B-spline order: the order claims apply.
  bool states_orders() const { return !by_cell.empty(); }
  static long long key(double cell_m) { return std::llround(cell_m * 1e9); }
  static double cell(long long k) { return static_cast<double>(k) * 1e-9; }
};

Ledger make_ledger(const std::vector<RunData>& runs, const std::vector<RunMetrics>& metrics) {
  if (runs.size() != metrics.size()) throw std::invalid_argument("evaluate_claims: runs and metrics differ in size");
  Ledger l;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunSettings& s = runs[i].settings;
    if (!s.in_series() || runs[i].status != "completed") continue;
    const long long cell = Ledger::key(s.cell_m);
    const std::string series = s.series_name();
    Entry& e = l.series_by_cell[cell][series];
    if (e.run != nullptr)
      throw std::runtime_error("two runs of series " + series + " at the same Δ: " + e.run->folder + " and " +
                               runs[i].folder);
    e = {&runs[i], &metrics[i], series, s.native, s.states_order, s.order};
    if (!s.states_order) continue;
    Entry& slot = l.by_cell[cell][s.order];
    if (slot.run != nullptr)
      throw std::runtime_error("two runs with q = " + std::to_string(s.order) + " and the same Δ: " +
                               slot.run->folder + " and " + runs[i].folder);
    slot = e;
  }
  return l;
}

/// How a series is named in a check: "q = 2" for a wcbsmpm order, the series name for another solver's.
std::string series_name(const Entry& e) {
  return e.native && e.states_order ? fmt::format("q = {}", e.order) : e.series;
}

std::string run_scope(const Entry& e, double cell_m) { return fmt::format("{}, Δ = {:g} m", series_name(e), cell_m); }

/// The uncertainties of one SRQ on one run, from the grid study and the sensitivity runs.
class Uncertainties {
 public:
  explicit Uncertainties(const ClaimUncertainties& u) : u_(u) {}

  /// For a comparison with the experiment: u_num² + u_input² + u_D². A missing u_input or u_D enters as 0
  /// and is named in the note; a missing u_num leaves the comparison without an uncertainty (INCONCLUSIVE).
  ClaimComparison against_experiment(const std::string& srq, const std::string& series, double cell_m) const {
    ClaimComparison c = numerical(srq, series, cell_m);
    const auto input = u_.u_input.find(srq);
    if (input != u_.u_input.end()) {
      c.u_input = input->second;
    } else {
      add_note(c, "u_input not measured");
    }
    const QuantityGridStudy* q = quantity(srq, series);
    if (q != nullptr && std::isfinite(q->experiment.u_data)) {
      c.u_data = q->experiment.u_data;
    } else {
      add_note(c, "u_D not available");
    }
    return c;
  }

  /// For a comparison of two orders on the same experiment and inputs: u_num alone. The experiment's and the
  /// inputs' uncertainties move both orders' values alike (the same curve, the same gate and c), so they are left
  /// out of the difference rather than counted twice.
  ClaimComparison numerical(const std::string& srq, const std::string& series, double cell_m) const {
    ClaimComparison c;
    c.u_num = nan;
    const QuantityGridStudy* q = quantity(srq, series);
    if (u_.study == nullptr) {
      c.note = "no grid study: u_num unknown";
    } else if (q == nullptr) {
      c.note = fmt::format("series {} not in the grid study: u_num unknown", series);
    } else {
      c.u_num = u_num_at(*q, cell_m);
      if (!std::isfinite(c.u_num))
        c.note = !q->no_reliable_estimate.empty()
                     ? "no reliable u_num: " + q->no_reliable_estimate
                     : fmt::format("Δ = {:g} m not in the grid study: u_num unknown", cell_m);
    }
    return c;
  }

  /// D of an SRQ as the grid study defines it (NaN without the study or the SRQ).
  double data(const std::string& srq, const std::string& series) const {
    const QuantityGridStudy* q = quantity(srq, series);
    return q != nullptr ? q->experiment.data : nan;
  }

 private:
  const QuantityGridStudy* quantity(const std::string& srq, const std::string& series) const {
    return u_.study != nullptr ? find_quantity(*u_.study, series, srq) : nullptr;
  }
  static void add_note(ClaimComparison& c, const std::string& s) { c.note += (c.note.empty() ? "" : "; ") + s; }
  const ClaimUncertainties& u_;
};

double combined(const ClaimComparison& c, bool with_experiment) {
  return with_experiment ? std::sqrt(c.u_num * c.u_num + c.u_input * c.u_input + c.u_data * c.u_data) : c.u_num;
}

/// A comparison with the experiment of SRQ `srq` on one run: `judge(u)` builds the comparison given u.
template <class Judge>
ClaimComparison with_experiment(const Uncertainties& u, const std::string& srq, const std::string& series,
                                double cell_m, std::string quantity, Judge judge) {
  ClaimComparison c = u.against_experiment(srq, series, cell_m);
  c.quantity = std::move(quantity);
  c.comparison = judge(combined(c, true));
  return c;
}

/// `better` < `worse` for two series' values of SRQ `srq` at one Δ (u_num of each).
ClaimComparison ordered(const Uncertainties& u, const std::string& srq, std::string quantity,
                        const std::string& s_better, double better, const std::string& s_worse, double worse,
                        double cell_m) {
  const ClaimComparison a = u.numerical(srq, s_better, cell_m), b = u.numerical(srq, s_worse, cell_m);
  ClaimComparison c;
  c.quantity = std::move(quantity);
  c.u_num = std::hypot(a.u_num, b.u_num);
  c.u_input = c.u_data = 0.0;
  c.note = a.note.empty() ? b.note : a.note;
  c.comparison = less_than(better, a.u_num, worse, b.u_num);
  return c;
}

Verdict combine_comparisons(const std::vector<ClaimComparison>& cs) {
  std::vector<Verdict> v;
  for (const auto& c : cs) v.push_back(c.comparison.verdict);
  return combine(v);
}

std::string comparison_text(const ClaimComparison& c) {
  const Comparison& x = c.comparison;
  const std::string value =
      x.relation == "within ±" ? fmt::format("E = {:+.4f}", x.value) : fmt::format("{:.4f}", x.value);
  const std::string reference =
      x.relation == "< 0" || x.relation == "> 0" ? std::string() : fmt::format(" {:.4f}", x.reference);
  const std::string u = std::isfinite(x.u) ? fmt::format("u = {:.4f}", x.u) : std::string("u unknown");
  return fmt::format("{}: {} {}{} ({}) {}", c.quantity, value, x.relation, reference, u, to_string(x.verdict));
}

ClaimCheck make_check(std::string scope, int q, double cell_m, bool counts, std::vector<ClaimComparison> cs,
                      std::string series = "") {
  ClaimCheck k;
  k.scope = std::move(scope);
  k.order = q;
  k.series = std::move(series);
  k.cell_m = cell_m;
  k.counts = counts;
  k.verdict = combine_comparisons(cs);
  for (const auto& c : cs) k.detail += (k.detail.empty() ? "" : "; ") + comparison_text(c);
  k.comparisons = std::move(cs);
  return k;
}

/// How far a comparison lies from flipping, in units of k u (the deciding passing comparison is the nearest).
double closeness(const Comparison& c) {
  return c.u > 0.0 ? c.margin / (c.k * c.u) : std::numeric_limits<double>::infinity();
}

GridVerdict grid_verdict(const Claim& c, double cell_m) {
  GridVerdict g;
  g.cell_m = cell_m;
  std::vector<Verdict> v;
  for (const auto& k : c.checks)
    if (k.counts && same_cell(k.cell_m, cell_m)) {
      v.push_back(k.verdict);
      g.comparisons.insert(g.comparisons.end(), k.comparisons.begin(), k.comparisons.end());
    }
  g.verdict = combine(v);
  auto first = [&](Verdict wanted) {
    return std::find_if(g.comparisons.begin(), g.comparisons.end(),
                        [&](const ClaimComparison& x) { return x.comparison.verdict == wanted; });
  };
  auto it = first(Verdict::fail);
  if (it == g.comparisons.end()) it = first(Verdict::inconclusive);
  if (it == g.comparisons.end())
    it = std::min_element(g.comparisons.begin(), g.comparisons.end(), [](const auto& a, const auto& b) {
      return closeness(a.comparison) < closeness(b.comparison);
    });
  if (it != g.comparisons.end()) g.deciding = *it;
  return g;
}

/// The claim's verdicts at the paper's Δ and at the finest Δ with a counted check, and its summary.
void finish(Claim& c) {
  double finest = std::numeric_limits<double>::infinity();
  bool at_paper = false;
  for (const auto& k : c.checks) {
    if (!k.counts || !(k.cell_m > 0.0)) continue;
    finest = std::min(finest, k.cell_m);
    at_paper = at_paper || same_cell(k.cell_m, paper_cell_m);
  }
  if (at_paper) c.at_paper_grid = grid_verdict(c, paper_cell_m);
  if (std::isfinite(finest) && !same_cell(finest, paper_cell_m)) c.at_finest_grid = grid_verdict(c, finest);
  c.verdict = c.at_paper_grid ? c.at_paper_grid->verdict : Verdict::inconclusive;
  if (!c.summary.empty()) return;
  auto part = [](const GridVerdict& g) {
    return fmt::format("Δ = {:g} m: {} ({})", g.cell_m, to_string(g.verdict), meaning(g.verdict));
  };
  if (c.at_paper_grid) c.summary = part(*c.at_paper_grid);
  if (c.at_finest_grid) c.summary += (c.summary.empty() ? "" : "; finest ") + part(*c.at_finest_grid);
  if (c.summary.empty()) c.summary = "no run of the paper's set-up to judge it on";
}

// ---- C1: front -------------------------------------------------------------------------------

Claim claim_c1(const Ledger& l, const Uncertainties& u) {
  const std::string bounds = fmt::format(
      "the front L* RMS against the digitised front over T* ∈ [0, 2.42] is ≤ {:.2f}, the arrival at the right wall is "
      "within ±{:.2f} T* of the experiment's, and the mean L* difference is < 0 over the first third of that window "
      "and > 0 over the last third, each beyond k u",
      tolerance::front_rms, tolerance::front_arrival);
  Claim c{
      "C1",
      "Front position L*(T*) agrees with the experiment; the time the front reaches the right wall agrees; "
      "early on the simulated front is slightly slower than the experiment, later slightly faster.",
      l.states_orders() ? fmt::format("For q = 2 and 3 at each Δ: {} (q = 1: reported against the sanity bounds {:.1f} "
                                    "and ±{:.1f}).",
                                    bounds, tolerance::sanity_front_rms, tolerance::sanity_front_arrival)
                      : fmt::format("For each series at each resolution: {}.", bounds),
      Verdict::inconclusive,
      "",
      std::nullopt,
      std::nullopt,
      {}};
  for (const auto& [key, series] : l.series_by_cell)
    for (const auto& [name, e] : series) {
      const double cell = Ledger::cell(key);
      const FrontMetrics& f = e.metrics->front;
      const bool sanity = e.states_order && e.order < 2;
      const double rms_bound = sanity ? tolerance::sanity_front_rms : tolerance::front_rms;
      const double arrival_bound = sanity ? tolerance::sanity_front_arrival : tolerance::front_arrival;
      // D of the arrival as the grid study defines it (the same D as its V&V 20 row), else the metrics' own.
      const double d_arrival = u.data("front_arrival_T_star", name);
      const double arrival_error = std::isfinite(d_arrival) ? f.arrival - d_arrival : f.arrival_error;
      const std::string qs = series_name(e);
      std::vector<ClaimComparison> cs{
          with_experiment(u, "front_rms_L_star", name, cell, "front L* RMS, " + qs,
                          [&](double uu) { return at_most(f.window.rms, uu, rms_bound); }),
          with_experiment(u, "front_arrival_T_star", name, cell, "front arrival T* − experiment, " + qs,
                          [&](double uu) { return within(arrival_error, uu, arrival_bound); })};
      if (!sanity) {
        cs.push_back(with_experiment(u, "front_mean_early_L_star", name, cell, "mean ΔL* first third, " + qs,
                                     [&](double uu) { return negative(f.early.mean, uu); }));
        cs.push_back(with_experiment(u, "front_mean_late_L_star", name, cell, "mean ΔL* last third, " + qs,
                                     [&](double uu) { return positive(f.late.mean, uu); }));
      }
      c.checks.push_back(make_check(run_scope(e, cell), e.order, cell, !sanity, std::move(cs), name));
    }
  finish(c);
  return c;
}

// ---- C2: gauges ------------------------------------------------------------------------------

/// The gauge RMS of a run as its SRQ averages it: the mean over the measured series of the pre-reflection RMS.
double mean_rms(const GaugeMetrics& g) {
  double sum = 0.0;
  for (const auto& [series, d] : g.pre_reflection) sum += d.rms;
  return g.pre_reflection.empty() ? nan : sum / static_cast<double>(g.pre_reflection.size());
}

Claim claim_c2(const Ledger& l, const Uncertainties& u) {
  Claim c{
      "C2",
      "Water levels H*1…H*4 agree with the experiment (h1 falls, h2–h4 rise).",
      fmt::format("For {} at each Δ, at H1–H4: the RMS of H* against the ETSIN series (mean over 01 and 02; "
                  "H1: 01) on the pre-reflection windows (H1–H3 T* ∈ [0, 6], H4 [0, 5.5]) is ≤ {:.2f} beyond k u, "
                  "H* read as the volume depth where the run gives it (a layer's surface; a sheet falling from the "
                  "closed ceiling counts its volume, not its height); H1 ends the window lower than it starts, H2–H4 "
                  "rise. The paper's rule (the largest particle y) is reported beside it, not counted.",
                  l.states_orders() ? "q = 1, 2, 3" : "each series", tolerance::gauge_rms_pre_reflection),
      Verdict::inconclusive,
      "",
      std::nullopt,
      std::nullopt,
      {}};
  for (const auto& [key, series] : l.series_by_cell)
    for (const auto& item : series) {
      // Named, not structured bindings: the lambda below captures them (clang 14 refuses captured bindings).
      const std::string& sname = item.first;
      const Entry& e = item.second;
      const double cell = Ledger::cell(key);
      const RunMetrics& literal = *e.metrics;
      const bool has_robust = literal.robust_rules != nullptr;
      auto gauge_checks = [&](const RunMetrics& m, const char* rule, const char* srq_suffix) {
        std::vector<ClaimComparison> cs;
        for (const auto& [name, g] : m.gauges) {
          const std::string qs = fmt::format("{} {}, {}", name, rule, series_name(e));
          const double rms = mean_rms(g);
          cs.push_back(with_experiment(u, name + srq_suffix, sname, cell, "H* RMS at " + qs, [&](double uu) {
            return at_most(rms, uu, tolerance::gauge_rms_pre_reflection);
          }));
          // The trend, against the numerical uncertainty of the same reading's RMS at that gauge (its level's
          // uncertainty on the RMS scale): H1 drains (≈ 0.6 H*), H2–H4 fill from dry.
          const ClaimComparison scale = u.numerical(name + srq_suffix, sname, cell);
          ClaimComparison t = scale;
          if (name == "H1") {
            t.quantity = "H1 falls (end < start), " + qs;
            t.comparison = less_than(g.value_end, scale.u_num, g.value_start, scale.u_num);
          } else {
            t.quantity = name + " rises (largest H* > start), " + qs;
            t.comparison = positive(g.value_max_pre - g.value_start, scale.u_num);
          }
          cs.push_back(std::move(t));
        }
        return cs;
      };
      // A run without the volume-depth columns (Hvol_*) is judged by the paper's rule alone.
      if (has_robust)
        c.checks.push_back(make_check(run_scope(e, cell) + ", volume depth", e.order, cell, true,
                                      gauge_checks(*literal.robust_rules, "(volume depth)", "_rms_Hvol_star"), sname));
      c.checks.push_back(make_check(run_scope(e, cell) + ", paper's rule", e.order, cell, !has_robust,
                                    gauge_checks(literal, "(paper's rule)", "_rms_H_star"), sname));
    }
  finish(c);
  return c;
}

// ---- C3 and C4: trends with order per Δ ------------------------------------------------------------

/// The consecutive orders run at one Δ, (lower, higher).
std::vector<std::pair<int, int>> order_pairs(const std::map<int, Entry>& o) {
  std::vector<std::pair<int, int>> p;
  for (auto it = o.begin(); it != o.end() && std::next(it) != o.end(); ++it)
    p.emplace_back(it->first, std::next(it)->first);
  return p;
}

/// The check of an ordering claim at one Δ: it counts when there are two orders to compare.
ClaimCheck ordering_check(double cell_m, std::vector<ClaimComparison> cs) {
  const bool any = !cs.empty();  // before cs is moved: the order of a call's arguments is unspecified
  ClaimCheck k = make_check(fmt::format("Δ = {:g} m", cell_m), 0, cell_m, any, std::move(cs));
  if (!any) k.detail = "fewer than two orders at this Δ";
  return k;
}

Claim claim_c3(const Ledger& l, const Uncertainties& u) {
  Claim c{
      "C3",
      "Agreement with the experiment improves as the B-spline order increases (orders 1 → 2 → 3).",
      "At each Δ, for each pair of consecutive orders run: the higher order's front L* RMS and its gauge score (the "
      "mean over H1–H4 of the volume-depth H* RMS) are both smaller than the lower order's by more than k u, u "
      "the combined numerical uncertainty of the two values (the experiment and the inputs are common to both).",
      Verdict::inconclusive,
      "",
      std::nullopt,
      std::nullopt,
      {}};
  for (const auto& [key, orders] : l.by_cell) {
    const double cell = Ledger::cell(key);
    std::vector<ClaimComparison> cs;
    for (const auto& [lo, hi] : order_pairs(orders)) {
      const RunMetrics& a = *orders.at(lo).metrics;
      const RunMetrics& b = *orders.at(hi).metrics;
      const std::string& s_lo = orders.at(lo).series;
      const std::string& s_hi = orders.at(hi).series;
      cs.push_back(ordered(u, "front_rms_L_star", fmt::format("front L* RMS q = {} < q = {}", hi, lo), s_hi,
                           b.front.window.rms, s_lo, a.front.window.rms, cell));
      // The gauge score's u: the mean of its gauges' u_num (fully correlated, the conservative bound).
      auto score = [&](const RunMetrics& m, const std::string& sq, double& u_mean) {
        const RunMetrics& r = m.robust_rules ? *m.robust_rules : m;
        double s = 0.0, us = 0.0;
        int n = 0;
        for (const auto& [name, g] : r.gauges) {
          s += mean_rms(g);
          us += u.numerical(name + "_rms_Hvol_star", sq, cell).u_num;
          ++n;
        }
        u_mean = n ? us / n : nan;
        return n ? s / n : nan;
      };
      double ua = nan, ub = nan;
      const double sa = score(a, s_lo, ua), sb = score(b, s_hi, ub);
      ClaimComparison g;
      g.quantity = fmt::format("gauge score q = {} < q = {}", hi, lo);
      g.u_num = std::hypot(ua, ub);
      g.u_input = g.u_data = 0.0;
      g.comparison = less_than(sb, ub, sa, ua);
      if (!std::isfinite(g.u_num)) g.note = "a gauge's volume-depth RMS: u_num unknown";
      cs.push_back(std::move(g));
    }
    c.checks.push_back(ordering_check(cell, std::move(cs)));
  }
  finish(c);
  return c;
}

Claim claim_c4(const Ledger& l, const Uncertainties& u) {
  Claim c{
      "C4",
      "Higher order gives smoother gauge curves (less saw-tooth).",
      "At each Δ, at every gauge, for each pair of consecutive orders run: the total variation per unit T* of H*(T*) "
      "over T* ∈ [0, 8] (the paper's gauge rule, resampled on the experiment's 300 Hz grid) is smaller at the "
      "higher order by more than k u, u the combined numerical uncertainty of the two values.",
      Verdict::inconclusive,
      "",
      std::nullopt,
      std::nullopt,
      {}};
  for (const auto& [key, orders] : l.by_cell) {
    const double cell = Ledger::cell(key);
    std::vector<ClaimComparison> cs;
    for (const auto& [lo, hi] : order_pairs(orders))
      for (const auto& [name, g] : orders.at(hi).metrics->gauges) {
        const auto other = orders.at(lo).metrics->gauges.find(name);
        if (other == orders.at(lo).metrics->gauges.end()) continue;
        cs.push_back(ordered(u, name + "_tv_per_t_star", fmt::format("{} TV per T* q = {} < q = {}", name, hi, lo),
                             orders.at(hi).series, g.tv_whole, orders.at(lo).series, other->second.tv_whole, cell));
      }
    c.checks.push_back(ordering_check(cell, std::move(cs)));
  }
  finish(c);
  return c;
}

// ---- C5, C6: cost (needs the performance study) -----------------------------------------------------

Claim claim_cost(const Ledger& l, const char* id, const char* statement) {
  Claim c{id,
          statement,
          "Needs the cost study (wcbsmpm bench: serial, several resolutions), which wcbsmpm-validate does not read: "
          "INCONCLUSIVE here; wcbsmpm-report judges C5 and C6 from bench.csv.",
          Verdict::inconclusive,
          "",
          std::nullopt,
          std::nullopt,
          {}};
  ClaimCheck k;
  k.scope = "all runs";
  k.counts = false;
  std::string detail;
  for (const auto& [cell, orders] : l.by_cell)
    for (const auto& [q, rm] : orders) {
      const RunCost& cost = rm.run->cost;
      detail += fmt::format("{}q{} Δ {:g}: {:.3f} ms/step ({} thread{})", detail.empty() ? "" : "; ", q,
                            Ledger::cell(cell), cost.ms_per_step, cost.threads, cost.threads == 1 ? "" : "s");
    }
  k.detail = detail.empty() ? "no runs" : detail;
  c.checks.push_back(std::move(k));
  c.summary = "INCONCLUSIVE without the cost study (bench.csv); the report judges it from wcbsmpm bench";
  return c;
}

// ---- C7: velocity fields ------------------------------------------------------------------------

Claim claim_c7(const Ledger& l) {
  Claim c{
      "C7",
      "Velocity profiles agree with the experiment and become more alike as the order increases.",
      fmt::format("(a) No experimental velocity field ships: not judged. (b) At each Δ with q = 1, 2, 3, at t = "
                  "0.32, 0.41, 0.46 s (the paper's Fig. 6): the relative RMS difference of the bin-averaged "
                  "velocity (bins of 2Δ) between q = 2 and 3 is smaller than between q = 1 and 2 by more than the "
                  "runs' own scatter at that instant (k u = {:.0f} %, {:.0f} % and {:.0f} % of the larger, measured "
                  "under rounding-level perturbations).",
                  100.0 * tolerance::velocity_order_resolution[0], 100.0 * tolerance::velocity_order_resolution[1],
                  100.0 * tolerance::velocity_order_resolution[2]),
      Verdict::inconclusive,
      "",
      std::nullopt,
      std::nullopt,
      {}};
  ClaimCheck experimental;
  experimental.scope = "experimental velocity field";
  experimental.counts = false;
  experimental.detail =
      "no experimental velocity field in reference_data/; the report shows the snapshots side by side";
  c.checks.push_back(experimental);
  for (const auto& [key, orders] : l.by_cell) {
    const double cell = Ledger::cell(key);
    ClaimCheck k;
    k.scope = fmt::format("Δ = {:g} m", cell);
    k.cell_m = cell;
    if (!orders.count(1) || !orders.count(2) || !orders.count(3)) {
      k.detail = "needs q = 1, 2 and 3";
      c.checks.push_back(std::move(k));
      continue;
    }
    try {
      std::vector<ClaimComparison> cs;
      const double bin = 2.0 * cell;
      constexpr double time_match_s = 1e-4;  // a snapshot is taken within half a step of the requested time
      static_assert(std::size(velocity_snapshot_times_s) == std::size(tolerance::velocity_order_resolution));
      for (std::size_t i = 0; i < std::size(velocity_snapshot_times_s); ++i) {
        const double t = velocity_snapshot_times_s[i];
        const Snapshot s1 = snapshot_at(*orders.at(1).run, t, time_match_s);
        const Snapshot s2 = snapshot_at(*orders.at(2).run, t, time_match_s);
        const Snapshot s3 = snapshot_at(*orders.at(3).run, t, time_match_s);
        const double d12 = compare_velocity_fields(s1, s2, bin).relative_rms;
        const double d23 = compare_velocity_fields(s2, s3, bin).relative_rms;
        // The resolution is k u of the difference d12 − d23 (velocity_order_verdict's rule, restated as one).
        ClaimComparison x;
        x.quantity = fmt::format("|q2 − q3| < |q1 − q2| at t = {:g} s", t);
        x.u_num = tolerance::velocity_order_resolution[i] * std::max(d12, d23) / coverage_factor;
        x.u_input = x.u_data = 0.0;
        x.comparison = less_than(d23, x.u_num, d12, 0.0);
        x.comparison.verdict = velocity_order_verdict(d12, d23, tolerance::velocity_order_resolution[i]);
        cs.push_back(std::move(x));
      }
      k = make_check(k.scope, 0, cell, true, std::move(cs));
    } catch (const std::exception& e) {
      k.detail = e.what();
    }
    c.checks.push_back(std::move(k));
  }
  finish(c);
  return c;
}

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json to_json(const GridVerdict& g) {
  json cs = json::array();
  for (const auto& c : g.comparisons) cs.push_back(to_json(c));
  return {{"cell_m", g.cell_m},
          {"verdict", to_string(g.verdict)},
          {"meaning", meaning(g.verdict)},
          {"deciding", g.deciding ? to_json(*g.deciding) : json(nullptr)},
          {"comparisons", cs}};
}

}  // namespace

Verdict velocity_order_verdict(double d12, double d23, double resolution) {
  if (!std::isfinite(d12) || !std::isfinite(d23)) return Verdict::inconclusive;
  if (std::abs(d12 - d23) <= resolution * std::max(d12, d23)) return Verdict::inconclusive;
  return d23 < d12 ? Verdict::pass : Verdict::fail;
}

std::vector<Claim> evaluate_claims(const std::vector<RunData>& runs, const std::vector<RunMetrics>& metrics,
                                   const ClaimUncertainties& uncertainties) {
  const Ledger l = make_ledger(runs, metrics);
  const Uncertainties u(uncertainties);
  // The order claims are about the B-spline order: only runs that state one have them.
  if (!l.states_orders()) return {claim_c1(l, u), claim_c2(l, u)};
  return {claim_c1(l, u),
          claim_c2(l, u),
          claim_c3(l, u),
          claim_c4(l, u),
          claim_cost(l, "C5", "Cost per step grows by about 1.5× per order."),
          claim_cost(l, "C6",
                     "For every order, cost per step grows at the same, roughly linear, rate with the number "
                     "of background cells."),
          claim_c7(l)};
}

json to_json(const ClaimComparison& c) {
  const Comparison& x = c.comparison;
  return {{"quantity", c.quantity},
          {"value", number(x.value)},
          {"reference", number(x.reference)},
          {"relation", x.relation},
          {"E", number(x.difference)},
          {"margin", number(x.margin)},
          {"u", number(x.u)},
          {"k", x.k},
          {"u_num", number(c.u_num)},
          {"u_input", number(c.u_input)},
          {"u_D", number(c.u_data)},
          {"verdict", to_string(x.verdict)},
          {"meaning", meaning(x.verdict)},
          {"note", c.note}};
}

json to_json(const Claim& c) {
  json checks = json::array();
  for (const auto& k : c.checks) {
    json cs = json::array();
    for (const auto& x : k.comparisons) cs.push_back(to_json(x));
    checks.push_back({{"scope", k.scope},
                      {"order", k.order},
                      {"series", k.series},
                      {"cell_m", k.cell_m},
                      {"verdict", to_string(k.verdict)},
                      {"counts", k.counts},
                      {"detail", k.detail},
                      {"comparisons", cs}});
  }
  return {{"id", c.id},
          {"statement", c.statement},
          {"reading", c.reading},
          {"verdict", to_string(c.verdict)},
          {"meaning", meaning(c.verdict)},
          {"coverage_k", coverage_factor},
          {"summary", c.summary},
          {"at_paper_grid", c.at_paper_grid ? to_json(*c.at_paper_grid) : json(nullptr)},
          {"at_finest_grid", c.at_finest_grid ? to_json(*c.at_finest_grid) : json(nullptr)},
          {"checks", checks}};
}

json to_json(const std::vector<Claim>& claims) {
  json j = json::array();
  for (const auto& c : claims) j.push_back(to_json(c));
  return j;
}

}  // namespace wcbsmpm::validation
