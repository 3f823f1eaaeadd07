// Implementation of grid_study.hpp.
#include "validation/grid_study.hpp"

#include "validation/markdown_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <tuple>
#include <stdexcept>

namespace wcbsmpm::validation {
namespace {

using nlohmann::json;

std::string num(double v, const char* spec = "{:.5g}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : std::string("—");
}

const ExperimentalValue* find_experiment(const std::vector<ExperimentalValue>& experiment, const std::string& name) {
  const auto it =
      std::find_if(experiment.begin(), experiment.end(), [&](const ExperimentalValue& e) { return e.name == name; });
  return it == experiment.end() ? nullptr : &*it;
}

/// grid_convergence() on one SRQ, the U the report uses and, at the finest grid, V&V 20.
void study_quantity(QuantityGridStudy& s, const GridStudyOptions& options) {
  s.u_num.assign(s.grids.size(), not_computed);
  const auto bad =
      std::find_if(s.grids.begin(), s.grids.end(), [](const GridValue& g) { return !std::isfinite(g.value); });
  if (bad != s.grids.end()) {
    s.note = fmt::format("not studied: no value at Δ = {:g} m (the run does not give this SRQ)",
                         s.cell_m[static_cast<std::size_t>(bad - s.grids.begin())]);
  } else {
    try {
      s.convergence = grid_convergence(s.grids, {options.formal_order, 0.0, s.lower_bound});
    } catch (const std::invalid_argument& e) {
      s.note = std::string("not studied: ") + e.what();
    }
  }
  if (s.convergence) {
    const ThreeGridEstimate& t = s.convergence->three_grid;
    const UsedUncertainty u = used_uncertainty(*s.convergence);
    s.procedure = u.procedure;
    s.uncertainty = u.uncertainty;
    s.extrapolated = u.extrapolated;
    s.uncertainty_per_grid = u.uncertainty_per_grid;
    s.reliable = u.reliable;
    s.no_reliable_estimate = u.no_reliable_estimate;
    for (std::size_t i = 0; i < u.uncertainty_per_grid.size() && i < s.u_num.size(); ++i)
      s.u_num[i] = standard_numerical_uncertainty(u.uncertainty_per_grid[i], u.safety_factor);
    s.note = s.convergence->least_squares
                 ? fmt::format("three finest grids: {}; all grids: {}", t.note, s.convergence->least_squares->note)
                 : t.note;
  } else {
    s.no_reliable_estimate = s.note;
  }
  const auto u_input = options.u_input.find(s.name);
  if (u_input != options.u_input.end()) s.u_input = u_input->second;

  const double simulated = s.grids.empty() ? not_found : s.grids.front().value;
  std::string missing;
  if (!std::isfinite(simulated))
    missing = "no S at the finest grid";
  else if (!std::isfinite(s.experiment.data))
    missing = s.experiment.note.empty() ? "no experimental value D" : s.experiment.note;
  else if (!std::isfinite(s.uncertainty))
    missing = "no numerical uncertainty";
  if (!missing.empty()) {
    s.no_validation = missing;
    return;
  }
  // Cannot tell: no estimate the grids support, or a U that is a bound (F_s = 3) larger than |S| itself.
  const double fs = used_uncertainty(*s.convergence).safety_factor;
  std::string unreliable;
  if (!s.reliable)
    unreliable = "no reliable numerical estimate (" + s.no_reliable_estimate + ")";
  else if (fs != gci::safety_factor && s.uncertainty > std::abs(simulated))
    unreliable = fmt::format("the numerical uncertainty U = {:.3g} is a bound (F_s = {:g}) larger than |S| = {:.3g}",
                             s.uncertainty, fs, std::abs(simulated));
  QuantityValidation v;
  v.u_input_measured = std::isfinite(s.u_input);
  v.u_data_available = std::isfinite(s.experiment.u_data);
  v.comparison =
      compare_with_experiment(simulated, s.experiment.data, s.u_num.front(), v.u_input_measured ? s.u_input : 0.0,
                              v.u_data_available ? s.experiment.u_data : 0.0, unreliable);
  if (!v.u_input_measured) v.flags = "u_input not measured";
  if (!v.u_data_available) v.flags += v.flags.empty() ? "u_D not available" : "; u_D not available";
  s.validation = std::move(v);
}

json three_grid_json(const ThreeGridEstimate& t) {
  return {{"h_m", {t.h1, t.h2, t.h3}},
          {"values", {t.phi1, t.phi2, t.phi3}},
          {"r21", t.r21},
          {"r32", t.r32},
          {"eps21", t.eps21},
          {"eps32", t.eps32},
          {"convergence_ratio", t.convergence_ratio},
          {"type", to_string(t.type)},
          {"observed_order", t.observed_order},
          {"order_converged", t.order_converged},
          {"order_plausible", t.order_plausible},
          {"rule", to_string(t.rule)},
          {"order_used", t.order_used},
          {"safety_factor", t.safety_factor},
          {"extrapolated", t.extrapolated},
          {"approximate_relative_error", t.approximate_relative_error},
          {"extrapolated_relative_error", t.extrapolated_relative_error},
          {"gci_fine_abs", t.gci_fine_abs},
          {"gci_fine", t.gci_fine},
          {"uncertainty_per_grid", t.uncertainty_per_grid},
          {"data_range", t.data_range},
          {"reliable", t.reliable},
          {"no_reliable_estimate", t.no_reliable_estimate},
          {"note", t.note}};
}

json fit_json(const ExpansionFit& f) {
  return {{"form", to_string(f.form)},
          {"weighted", f.weighted},
          {"order", f.order},
          {"order_at_bound", f.order_at_bound},
          {"extrapolated", f.extrapolated},
          {"standard_deviation", f.standard_deviation},
          {"fitted", f.fitted}};
}

json least_squares_json(const LeastSquaresEstimate& l) {
  json fixed = json::array();
  for (const auto& f : l.fixed_fits) fixed.push_back(fit_json(f));
  return {{"n_grids", l.n_grids},
          {"order", l.order},
          {"order_at_bound", l.order_at_bound},
          {"free_fit", fit_json(l.free_fit)},
          {"fixed_fits", fixed},
          {"rule", to_string(l.rule)},
          {"used_form", l.used_form ? json(to_string(*l.used_form)) : json(nullptr)},
          {"used_weighted", l.used_weighted},
          {"extrapolated", l.extrapolated},
          {"standard_deviation", l.standard_deviation},
          {"data_range_parameter", l.data_range_parameter},
          {"data_range", l.data_range},
          {"error_estimate", l.error_estimate},
          {"fit_residual", l.fit_residual},
          {"safety_factor", l.safety_factor},
          {"uncertainty", l.uncertainty},
          {"uncertainty_per_grid", l.uncertainty_per_grid},
          {"reliable", l.reliable},
          {"no_reliable_estimate", l.no_reliable_estimate},
          {"note", l.note}};
}

json validation_json(const QuantityValidation& v) {
  const ValidationComparison& c = v.comparison;
  return {{"S", c.simulation},
          {"D", c.data},
          {"E", c.comparison_error},
          {"u_num", c.u_num},
          {"u_input", v.u_input_measured ? json(c.u_input) : json(nullptr)},
          {"u_input_measured", v.u_input_measured},
          {"u_D", v.u_data_available ? json(c.u_data) : json(nullptr)},
          {"u_D_available", v.u_data_available},
          {"u_val", c.u_val},
          {"abs_E_over_u_val", c.u_val > 0.0 ? json(std::abs(c.comparison_error) / c.u_val) : json(nullptr)},
          {"k", c.k},
          {"interval", {c.model_error_low, c.model_error_high}},
          {"verdict", to_string(c.verdict)},
          {"meaning", c.meaning},
          {"flags", v.flags}};
}

}  // namespace

UsedUncertainty used_uncertainty(const GridConvergence& c) {
  if (c.least_squares) {
    const LeastSquaresEstimate& l = *c.least_squares;
    return {fmt::format("Eça & Hoekstra least squares ({} grids)", l.n_grids),
            l.uncertainty,
            l.reliable ? l.extrapolated : not_computed,
            l.uncertainty_per_grid,
            l.safety_factor,
            l.rule == LeastSquaresRule::data_range,
            l.reliable,
            l.no_reliable_estimate};
  }
  const ThreeGridEstimate& t = c.three_grid;
  return {"Celik et al. GCI_fine (three grids)",
          t.gci_fine_abs,
          t.reliable ? t.extrapolated : not_computed,
          t.uncertainty_per_grid,
          t.safety_factor,
          t.rule == UncertaintyRule::data_range,
          t.reliable,
          t.no_reliable_estimate};
}

std::string OrderGridStudy::name() const { return native ? fmt::format("q = {}", order) : series; }

const QuantityGridStudy* find_quantity(const DambreakGridStudy& study, int order, const std::string& name) {
  for (const auto& o : study.orders)
    if (o.native && o.order == order)
      for (const auto& q : o.quantities)
        if (q.name == name) return &q;
  return nullptr;
}

const QuantityGridStudy* find_quantity(const DambreakGridStudy& study, const std::string& series,
                                       const std::string& name) {
  for (const auto& o : study.orders)
    if (o.series == series)
      for (const auto& q : o.quantities)
        if (q.name == name) return &q;
  return nullptr;
}

double u_num_at(const QuantityGridStudy& q, double cell_m) {
  for (std::size_t i = 0; i < q.cell_m.size() && i < q.u_num.size(); ++i)
    if (same_cell(q.cell_m[i], cell_m)) return q.u_num[i];
  return not_computed;
}

DambreakGridStudy grid_study(const std::vector<RunQuantities>& runs, const std::vector<ExperimentalValue>& experiment,
                             const GridStudyOptions& options) {
  DambreakGridStudy study;
  study.formal_order = options.formal_order;
  study.experiment = experiment;
  // wcbsmpm's orders first (ascending), then the other series by name.
  using Key = std::tuple<bool, int, std::string>;
  std::map<Key, std::vector<const RunQuantities*>> by_order;
  for (const auto& r : runs) {
    const std::string series = r.series.empty() ? fmt::format("wcbsmpm-q{}", r.order) : r.series;
    auto& same = by_order[Key{!r.native, r.native ? r.order : 0, series}];
    for (const RunQuantities* o : same)
      if (same_cell(o->cell_m, r.cell_m))
        throw std::runtime_error(fmt::format("grid study: two runs of series {} at Δ = {:g} m: {} and {}", series,
                                             r.cell_m, o->folder, r.folder));
    if (r.values.size() != runs.front().values.size() ||
        !std::equal(r.values.begin(), r.values.end(), runs.front().values.begin(),
                    [](const QuantityValue& a, const QuantityValue& b) { return a.name == b.name; }))
      throw std::runtime_error(fmt::format("grid study: {} lists other SRQs than {}", r.folder, runs.front().folder));
    same.push_back(&r);
  }

  for (auto& [key, group] : by_order) {
    OrderGridStudy o;
    o.native = !std::get<0>(key);
    o.order = std::get<1>(key);
    o.series = std::get<2>(key);
    o.solver = group.front()->solver;
    if (group.size() < dambreak_study::min_grids) {
      std::string cells;
      for (const RunQuantities* r : group) cells += fmt::format("{}{:g}", cells.empty() ? "" : ", ", r->cell_m);
      study.skipped.push_back(fmt::format("{}: {} cell size{} (Δ = {} m), at least {} needed", o.name(), group.size(),
                                          group.size() == 1 ? "" : "s", cells, dambreak_study::min_grids));
      continue;
    }
    std::sort(group.begin(), group.end(),
              [](const RunQuantities* a, const RunQuantities* b) { return a->h_m < b->h_m; });
    for (const RunQuantities* r : group) {
      o.runs.push_back(r->label);
      o.cell_m.push_back(r->cell_m);
      o.h_m.push_back(r->h_m);
    }
    for (std::size_t k = 0; k < group.front()->values.size(); ++k) {
      QuantityGridStudy s;
      s.name = group.front()->values[k].name;
      s.unit = group.front()->values[k].unit;
      s.lower_bound = group.front()->values[k].lower_bound;
      for (const RunQuantities* r : group) {
        s.cell_m.push_back(r->cell_m);
        s.grids.push_back({r->h_m, r->values[k].value});
      }
      if (const ExperimentalValue* e = find_experiment(experiment, s.name))
        s.experiment = *e;
      else
        s.experiment.name = s.name;
      study_quantity(s, options);
      o.quantities.push_back(std::move(s));
    }
    study.orders.push_back(std::move(o));
  }
  return study;
}

double representative_cell_size(const RunSettings& s) {
  if (!s.native) return s.cell_m;  // another solver's: its stated resolution_m is what refines
  const double hx = s.spacing_x_m > 0.0 ? s.spacing_x_m : s.cell_m;
  const double ny = std::max(1.0, std::round(s.tank_height_m / s.cell_m));
  return std::sqrt(hx * s.tank_height_m / ny);
}

DambreakGridStudy dambreak_grid_study(const std::vector<RunData>& runs, const Experiment& experiment,
                                      const GridStudyOptions& options) {
  std::vector<RunQuantities> selected;
  std::vector<std::string> skipped;
  const RunData* first = nullptr;
  for (const auto& r : runs) {
    if (!r.settings.in_series() || r.status != "completed") {
      skipped.push_back(fmt::format("{} ({}): {}", r.label, r.folder,
                                    r.status != "completed"
                                        ? fmt::format("status {}", r.status)
                                        : fmt::format("not the paper's set-up ({})", r.settings.variant())));
      continue;
    }
    if (!first) first = &r;
    selected.push_back({r.label, r.folder, r.settings.order, r.settings.cell_m, representative_cell_size(r.settings),
                        dambreak_quantities(r, experiment, options.quantities), r.settings.series_name(), r.settings.solver,
                        r.settings.native});
  }
  const std::vector<ExperimentalValue> data =
      first ? experimental_quantities(experiment, first->settings.wall_l_star(), options.quantities)
            : std::vector<ExperimentalValue>{};
  DambreakGridStudy study = grid_study(selected, data, options);
  study.definitions = describe_quantities(options.quantities);
  study.skipped.insert(study.skipped.begin(), skipped.begin(), skipped.end());
  return study;
}

json to_json(const DambreakGridStudy& study) {
  json j;
  j["formal_order"] = study.formal_order;
  j["formal_order_reason"] =
      "particles (2 x 2 per cell) are the moving quadrature points, at best second order in Δ, and carry and "
      "read the free surface: at most 2 for any q; Δt = 1e-5 s on every grid, so the time error is not refined "
      "(it stays in the extrapolated value); the probes' O(Δ) particle-centre offset is left to the observed order";
  j["uncertainty_used"] =
      "U: the Eça & Hoekstra (2014) least-squares U of each grid when the order has ≥ 4 grids (the procedure for "
      "four or more grids with scatter), else Celik et al.'s GCI (absolute); u_num = U/1.15 where U was formed "
      "with F_s = 1.25 (V&V 20 §2), U/√3 where it is a bound (F_s = 3 or the data-range rule: uniform on ±U, GUM "
      "4.3.7)";
  j["vv20_rule"] =
      "k = 2: FAIL (model-error finding) where 0 lies outside E ± k u_val, PASS (no model error resolved) where "
      "|E| ≤ k u_val, INCONCLUSIVE (cannot tell) where the grids support no numerical estimate or U is a bound "
      "larger than |S|";
  j["cell_size"] = "h = √(hx·hy) of the run's grid (Celik et al. eq. 1), hx from the manifest, hy = Ly/round(Ly/Δ)";
  json defs = json::object();
  for (const auto& d : study.definitions) defs[d.name] = {{"unit", d.unit}, {"definition", d.definition}};
  j["definitions"] = defs;
  json ex = json::object();
  for (const auto& e : study.experiment) ex[e.name] = {{"D", e.data}, {"u_D", e.u_data}, {"note", e.note}};
  j["experiment"] = ex;
  j["orders"] = json::array();
  j["peer_series"] = json::array();
  for (const auto& o : study.orders) {
    json oj;
    if (o.native) oj["order"] = o.order;
    oj["series"] = o.series;
    oj["solver"] = o.solver;
    oj["runs"] = o.runs;
    oj["cell_m"] = o.cell_m;
    oj["h_m"] = o.h_m;
    json qs = json::object();
    for (const auto& s : o.quantities) {
      json q;
      q["unit"] = s.unit;
      q["cell_m"] = s.cell_m;
      json h = json::array(), values = json::array();
      for (const auto& g : s.grids) {
        h.push_back(g.h);
        values.push_back(g.value);
      }
      q["h_m"] = h;
      q["values"] = values;
      const ThreeGridEstimate* t = s.convergence ? &s.convergence->three_grid : nullptr;
      q["p"] = t ? json(t->observed_order) : json(nullptr);
      q["type"] = t ? json(to_string(t->type)) : json(nullptr);
      q["rule"] = t ? json(to_string(t->rule)) : json(nullptr);
      q["extrapolated"] = s.extrapolated;
      q["gci_fine_abs"] = t ? json(t->gci_fine_abs) : json(nullptr);
      q["gci_fine"] = t ? json(t->gci_fine) : json(nullptr);
      q["U"] = s.uncertainty;
      q["U_per_grid"] = s.uncertainty_per_grid;
      q["u_num"] = s.u_num;
      q["reliable"] = s.reliable;
      q["no_reliable_estimate"] = s.no_reliable_estimate;
      q["lower_bound"] = std::isfinite(s.lower_bound) ? json(s.lower_bound) : json(nullptr);
      q["u_input"] = s.u_input;
      q["U_procedure"] = s.procedure;
      q["note"] = s.note;
      q["three_grid"] = t ? three_grid_json(*t) : json(nullptr);
      q["least_squares"] = s.convergence && s.convergence->least_squares
                               ? least_squares_json(*s.convergence->least_squares)
                               : json(nullptr);
      q["experiment"] = {{"D", s.experiment.data}, {"u_D", s.experiment.u_data}, {"note", s.experiment.note}};
      q["vv20"] = s.validation ? validation_json(*s.validation) : json(nullptr);
      if (!s.validation) q["vv20_missing"] = s.no_validation;
      qs[s.name] = std::move(q);
    }
    oj["quantities"] = std::move(qs);
    j[o.native ? "orders" : "peer_series"].push_back(std::move(oj));
  }
  j["skipped"] = study.skipped;
  return j;
}

namespace {
/// The V&V 20 table's first cell: the order of a wcbsmpm series, another solver's series name (escaped: it is data).
std::string series_cell(const OrderGridStudy& o) {
  return o.native ? std::to_string(o.order) : md_cell(md_text(o.series));
}
}  // namespace

std::string grid_study_markdown(const DambreakGridStudy& study) {
  std::string md;
  auto out = std::back_inserter(md);
  fmt::format_to(out, "# Dam-break grid study: solution verification and V&V 20\n\n");
  fmt::format_to(out,
                 "Written by `wcbsmpm-validate --grid-study`; the numbers are in `grid_study.json`. Per basis order, "
                 "each SRQ over the runs of the paper's set-up that differ only in Δ: Celik et al. (2008) on the "
                 "three finest grids (type from R = ε21/ε32, observed order p, extrapolated value, GCI_fine with "
                 "F_s = 1.25, or the data-range rule U = 3ΔM for oscillatory, divergent and degenerate data) and "
                 "Eça & Hoekstra (2014) least squares from four grids. Formal order {:g} for every q (the particles' "
                 "quadrature and transport limit it at any q; Δt = 1e-5 s on every grid, so the time error is not "
                 "refined; see `grid_study.json`). h = √(hx·hy) of each grid.\n\n",
                 study.formal_order);
  for (const auto& o : study.orders) {
    fmt::format_to(out, "## {}: grid convergence\n\n",
                   o.native ? o.name() : md_text(o.series) + " (" + md_text(o.solver) + ")");
    std::string head = "| SRQ | unit |", rule = "|---|---|";
    for (auto it = o.cell_m.rbegin(); it != o.cell_m.rend(); ++it) {
      head += fmt::format(" Δ = {:g} m |", *it);
      rule += "---|";
    }
    const bool least_squares = o.cell_m.size() >= 4;
    head += " type | R | p | φ_ext | GCI_fine | GCI_fine % | rule |";
    rule += "---|---|---|---|---|---|---|";
    if (least_squares) {
      head += " p (LS) | φ_0 (LS) | U (LS) |";
      rule += "---|---|---|";
    }
    fmt::format_to(out, "{}\n{}\n", head, rule);
    for (const auto& s : o.quantities) {
      std::string row = fmt::format("| {} | {} |", s.name, s.unit);
      for (auto it = s.grids.rbegin(); it != s.grids.rend(); ++it) row += fmt::format(" {} |", num(it->value));
      if (!s.convergence) {
        row += fmt::format(" {} |", s.note);
        for (int i = 0; i < (least_squares ? 9 : 6); ++i) row += " |";
      } else {
        const ThreeGridEstimate& t = s.convergence->three_grid;
        row += fmt::format(" {} | {} | {} | {} | {} | {} | {} |", to_string(t.type), num(t.convergence_ratio, "{:.3g}"),
                           num(t.observed_order, "{:.3g}"), num(t.extrapolated), num(t.gci_fine_abs, "{:.3g}"),
                           num(100.0 * t.gci_fine, "{:.3g}"), to_string(t.rule));
        if (least_squares) {
          const auto& l = s.convergence->least_squares;
          row += l ? fmt::format(" {} | {} | {} |", num(l->order, "{:.3g}"),
                                 num(l->reliable ? l->extrapolated : not_computed), num(l->uncertainty, "{:.3g}"))
                   : " | | |";
        }
      }
      fmt::format_to(out, "{}\n", row);
    }
    fmt::format_to(out, "\n");
  }
  for (const auto& s : study.skipped) fmt::format_to(out, "* not in the study: {}\n", s);
  if (!study.skipped.empty()) fmt::format_to(out, "\n");

  fmt::format_to(out, "## V&V 20 at the finest grid\n\n");
  fmt::format_to(out,
                 "E = S − D; u_val = √(u_num² + u_input² + u_D²) with u_num = U/1.15 where U was formed with F_s = "
                 "1.25, U/√3 where it is a bound (U: Eça & Hoekstra with ≥ 4 grids, else GCI_fine). k = 2: FAIL, a "
                 "model-error finding, where 0 lies outside E ± k u_val; PASS, no model error resolved, where |E| ≤ "
                 "k u_val; INCONCLUSIVE, cannot tell, where the grids support no numerical estimate or U is a bound "
                 "larger than |S|. An RMS SRQ's D is the score a perfect model gets (the repeat or digitisation "
                 "floor). A missing u_input or u_D enters as 0 and is flagged: u_val is then a lower bound and a "
                 "model-error finding is provisional.\n\n");
  fmt::format_to(out,
                 "| q | Δ (m) | SRQ | S | D | E | u_num | u_input | u_D | u_val | \\|E\\|/u_val | verdict | flags "
                 "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& o : study.orders)
    for (const auto& s : o.quantities) {
      if (!s.validation) {
        fmt::format_to(out, "| {} | {:g} | {} | {} | {} | | | | | | | no row | {} |\n", series_cell(o), o.cell_m.front(),
                       s.name, num(s.grids.front().value), num(s.experiment.data), s.no_validation);
        continue;
      }
      const QuantityValidation& v = *s.validation;
      const ValidationComparison& c = v.comparison;
      fmt::format_to(out, "| {} | {:g} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", series_cell(o),
                     o.cell_m.front(), s.name, num(c.simulation), num(c.data), num(c.comparison_error, "{:+.3g}"),
                     num(c.u_num, "{:.3g}"), v.u_input_measured ? num(c.u_input, "{:.3g}") : "—",
                     v.u_data_available ? num(c.u_data, "{:.3g}") : "—", num(c.u_val, "{:.3g}"),
                     c.u_val > 0.0 ? num(std::abs(c.comparison_error) / c.u_val, "{:.2f}") : "—", to_string(c.verdict),
                     v.flags.empty() ? c.meaning : c.meaning + "; " + v.flags);
    }
  return md;
}

}  // namespace wcbsmpm::validation
