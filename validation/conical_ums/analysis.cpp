// conical_ums campaign analysis (docs/validation-conical-ums.md): from the ramp runs of
// the tier's conditions (PSD, Bo_g, h0; each with its seeds), the metrics of vv-plan.md
// "conical-ums" against S2 Tables 7 and 8 (reference_data/conical_ums/quantities.toml):
//   - per condition: u_ms on the defluidization branch (the reference value) and the
//     fluidization peak, u_mb (bubbling onset), the pressure overshoot, the hysteresis
//     area, the bed expansion and the settled bed (height, voidage, bulk density), each
//     as the seed mean with its standard deviation; u_ms beside the experiment and the
//     paper's CFD-DEM with the relative errors; the semi-analytic u_ms of the same bed
//     (analysis/cone_fixed_bed at the run's settled voidage and height, the run's xi);
//   - Tables 7 and 8 cell by cell and the MRE of each column, against the experiment
//     and against the paper's CFD-DEM;
//   - the trends of the vv-plan table (u_ms increasing in h0 and in Bo_g, narrow-cut above
//     Gaussian, hysteresis and overshoot growing with Bo_g and h0), each with the seed
//     spread: a difference smaller than twice its standard error is "not resolved";
//   - the grid study (cases *-cells<nx>x<ny>): the GCI of u_ms (analysis/grid_convergence).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "common/error.hpp"
#include "results/metric_builders.hpp"
#include "solver/analysis/cone_fixed_bed.hpp"
#include "solver/analysis/grid_convergence.hpp"
#include "solver/coupling/drag_scale_factor.hpp"
#include "solver/io/case_file.hpp"
#include "solver/io/size_distribution.hpp"
#include "validation/campaign.hpp"
#include "validation/ensemble_metrics.hpp"
#include "validation/reference_values.hpp"
#include "validation/statement_metrics.hpp"
#include "validation/vv20.hpp"

namespace fbvv::validation {
namespace {

using results::CaseResult;
using results::Metric;
using results::Series;

const std::vector<int> kHeightsMm = {12, 24, 36, 48};

/// A condition of Tables 7-8 read from a case id "<psd>-bo<NN>-h<HH>mm[-cells<nx>x<ny>]".
struct Condition {
  std::string id, psd;  ///< psd: "gauss" | "narrow"
  int bond = 0, height_mm = 0;
  int cells_x = 0, cells_y = 0;  ///< grid-study variant (0: the base grid)
  int sector_deg = 0;            ///< sector-study variant "-cone<deg>" (0: the campaign's)
  bool variant() const { return cells_x != 0 || sector_deg != 0; }
};

std::optional<Condition> parse_condition(const std::string& id) {
  Condition c;
  c.id = id;
  char psd[16] = {0};
  int nx = 0, ny = 0;
  const int n = std::sscanf(id.c_str(), "%15[a-z]-bo%d-h%dmm-cells%dx%d", psd, &c.bond,
                            &c.height_mm, &nx, &ny);
  if (n < 3) return std::nullopt;
  c.psd = psd;
  if (n == 5) {
    c.cells_x = nx;
    c.cells_y = ny;
  }
  int deg = 0;
  const auto pos = id.find("-cone");
  if (pos != std::string::npos && std::sscanf(id.c_str() + pos, "-cone%d", &deg) == 1)
    c.sector_deg = deg;
  return c;
}

/// Mean, standard deviation and count of the finite values.
struct Stat {
  double mean = NAN, sd = NAN;
  int n = 0, missing = 0;
  double se() const { return n > 1 ? sd / std::sqrt(double(n)) : NAN; }
};

Stat stat_of(const std::vector<double>& x) {
  Stat s;
  double sum = 0;
  for (double v : x) {
    if (std::isfinite(v)) {
      sum += v;
      ++s.n;
    } else {
      ++s.missing;
    }
  }
  if (s.n == 0) return s;
  s.mean = sum / s.n;
  if (s.n > 1) {
    double sq = 0;
    for (double v : x)
      if (std::isfinite(v)) sq += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(sq / (s.n - 1));
  }
  return s;
}

double metric_or_nan(const CaseResult& r, const std::string& name) {
  for (const auto& m : r.metrics)
    if (m.name == name) return m.value;
  return NAN;
}

const Series* find_series(const CaseResult& r, const std::string& name) {
  for (const auto& s : r.series)
    if (s.name == name) return &s;
  return nullptr;
}

int column_or_minus(const Series& s, const std::string& name) {
  for (std::size_t k = 0; k < s.columns.size(); ++k)
    if (s.columns[k] == name) return static_cast<int>(k);
  return -1;
}

/// The packed bed's Delta P at the first ramp level over W/A (the fixed bed below u_ms).
double packed_pressure_drop_over_weight(const CaseResult& r) {
  const Series* s = find_series(r, "ramp_curve");
  if (s == nullptr || s->rows.empty()) return NAN;
  const int u = column_or_minus(*s, "dP up [Pa]"), w = column_or_minus(*s, "W/A [Pa]");
  if (u < 0 || w < 0) return NAN;
  return s->rows.front()[u] / s->rows.front()[w];
}

/// The cone wall's vertical force on the bed over the bed's weight, at the last output
/// before the gas starts (the settled bed: the share of the weight the inclined wall
/// carries through the particles).
double cone_wall_load_fraction(const CaseResult& r, double start_time) {
  const Series* s = find_series(r, "wall_forces");
  const double weight = metric_or_nan(r, "bed_mass") * 9.81;
  if (s == nullptr || !(weight > 0)) return NAN;
  const int v = column_or_minus(*s, "cone_vertical [N]");
  if (v < 0) return NAN;
  double best = NAN;
  for (const auto& row : s->rows)
    if (row[0] <= start_time + 1e-12) best = row[v];
  return best / weight;
}

const std::vector<std::string> kRunMetrics = {"u_ms_defluidization",
                                              "u_ms_fluidization_peak",
                                              "u_mb",
                                              "pressure_overshoot",
                                              "hysteresis_area_over_weight",
                                              "bed_expansion_max",
                                              "settled_bed_height",
                                              "settled_bed_voidage",
                                              "settled_bulk_density",
                                              "plateau_over_weight",
                                              "bed_mass",
                                              "packed_pressure_drop_over_weight",
                                              "cone_wall_load_fraction"};

struct ConditionResult {
  Condition c;
  std::map<std::string, Stat> stat;                  ///< by run metric
  std::map<std::string, std::vector<double>> seeds;  ///< by run metric: one value per seed
  double semi_analytic_ums = NAN;  ///< at the runs' mean settled voidage and height
  double drag_scale = NAN;         ///< the runs' xi (multiplier x xi(Bo_g))
};

/// The paper's reference column for a condition, or empty.
std::string paper_column(const Condition& c) {
  if (c.psd == "narrow") return c.bond == 25 ? "ums_paper_narrow_bo25" : "";
  return fmt::format("ums_paper_gaussian_bo{}", c.bond);
}

std::string column_label(const Condition& c) {
  return c.psd == "narrow" ? fmt::format("narrow-cut, Bo_g = {}", c.bond)
                           : fmt::format("Gaussian, Bo_g = {}", c.bond);
}

std::string column_key(const Condition& c) {
  return fmt::format("{}_bo{:02d}", c.psd, c.bond);
}

int height_index(int h_mm) {
  const auto it = std::find(kHeightsMm.begin(), kHeightsMm.end(), h_mm);
  if (it == kHeightsMm.end())
    throw InputError(fmt::format("conical_ums: h0 = {} mm is not one of S2's", h_mm));
  return static_cast<int>(it - kHeightsMm.begin());
}

/// Semi-analytic u_ms (Delta P A_in = W') of the case's bed at voidage eps and height h.
double semi_analytic_ums(const io::Case& k, double eps, double h, double* xi_out) {
  if (!std::isfinite(eps) || !std::isfinite(h) || !k.particles.random) return NAN;
  analysis::ConeFixedBedInputs in;
  in.geometry = k.cone.geometry;
  in.particle_diameter =
      io::sauter_mean_diameter(*k.particles.random) / k.coarse_graining.factor;  // the real d32
  in.particle_density = k.material.density;
  in.drag.viscosity = k.gas.viscosity;
  in.drag.density = k.gas.density;
  in.drag.shape_factor = k.gas.shape_factor;
  in.drag.drag_scale =
      k.gas.drag_scale_multiplier * (k.gas.drag_scale_from_bond_number
                                         ? coupling::drag_scale_factor(k.cohesion.bond_number)
                                         : k.gas.drag_scale);
  if (xi_out) *xi_out = in.drag.drag_scale;
  in.voidage = analysis::VoidageProfile::uniform(eps);
  return analysis::ConeFixedBed(in).minimum_spouting_velocity(h).by_pressure_drop;
}

/// An ordering a < b of two seed means: holds, and resolved if b - a exceeds twice the
/// standard error of the difference (with one seed each: never resolved).
struct Ordering {
  bool holds = false, resolved = false;
};

Ordering ordered(const Stat& a, const Stat& b) {
  Ordering o;
  o.holds = std::isfinite(a.mean) && std::isfinite(b.mean) && a.mean < b.mean;
  const double se = std::hypot(a.se(), b.se());
  o.resolved = o.holds && std::isfinite(se) && (b.mean - a.mean) > 2 * se;
  return o;
}

/// Trend statements over a chain of conditions ordered by the variable that should raise
/// the metric: one metric "holds" and one "resolved beyond the seed spread".
void chain_trend(const std::vector<const ConditionResult*>& chain, const std::string& metric,
                 const std::string& name, const std::string& what, bool judged, CaseResult& r) {
  if (chain.size() < 2) return;
  bool holds = true, resolved = true;
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const Ordering o = ordered(chain[k - 1]->stat.at(metric), chain[k]->stat.at(metric));
    holds = holds && o.holds;
    resolved = resolved && o.resolved;
  }
  r.metrics.push_back(paper_statement(judged, name, holds, what));
  r.metrics.push_back(results::info(
      name + "_resolved", resolved ? 1.0 : 0.0, "1",
      what + ": every step larger than twice its standard error over the seeds (0 with one "
             "seed, or where the noise could flip it)"));
}

/// The reference id of S2's MRE (recomputed from its own numbers) of a column key
/// "<psd>_bo<NN>".
std::string paper_mre_id(const std::string& key) {
  return key.rfind("narrow", 0) == 0
             ? std::string("mre_recomputed_narrow_bo25")
             : fmt::format("mre_recomputed_gaussian_bo{}", std::stoi(key.substr(key.size() - 2)));
}

/// One simulated cell of Tables 7-8: u_ms over the seeds beside the experiment and S2.
struct TableCell {
  Stat u;
  double experiment = NAN, paper = NAN;
};

std::string percent(double x) {
  return std::isfinite(x) ? fmt::format("{:+.1f} %", 100 * x) : std::string("—");
}

/// "0.372 ± 0.004 (S2 0.36)" and "+0.5 % / +3.3 %" for one cell; "not run" when absent.
std::pair<std::string, std::string> table_cells(const TableCell* t) {
  if (t == nullptr || !std::isfinite(t->u.mean)) return {"not run", ""};
  std::string v = t->u.n > 1 ? fmt::format("{:.3f} ± {:.3f}", t->u.mean, t->u.sd)
                             : fmt::format("{:.3f}", t->u.mean);
  if (std::isfinite(t->paper)) v += fmt::format(" (S2 {:.2f})", t->paper);
  return {v, percent((t->u.mean - t->experiment) / t->experiment) + " / " +
                 percent((t->u.mean - t->paper) / t->paper)};
}

/// S2's Table 7 or 8 with this campaign's u_ms: a row per h0 (experiment, then per column
/// the simulated value with S2's and the errors vs the experiment and vs S2), a last row
/// of MREs over the h0 simulated.
results::Table tables_7_8(const std::string& name, const std::string& title,
                          const std::vector<std::string>& keys,
                          const std::map<std::string, std::string>& labels,
                          const std::map<std::pair<std::string, int>, TableCell>& cells,
                          const ReferenceValues& paper, const std::string& note) {
  results::Table t{name, title, {"h0 [cm]", "experiment [m/s]"}, {}, note};
  for (const auto& k : keys) {
    t.columns.push_back(labels.at(k) + ": u_ms [m/s] (S2)");
    t.columns.push_back("error vs experiment / vs S2");
  }
  std::map<std::string, std::vector<double>> e_exp, e_pap;
  for (std::size_t hi = 0; hi < kHeightsMm.size(); ++hi) {
    std::vector<std::string> row{fmt::format("{:.1f}", kHeightsMm[hi] / 10.0),
                                 fmt::format("{:.2f}", paper.value("ums_experiment", hi))};
    for (const auto& k : keys) {
      const auto it = cells.find({k, kHeightsMm[hi]});
      const TableCell* c = it == cells.end() ? nullptr : &it->second;
      const auto [v, e] = table_cells(c);
      row.push_back(v);
      row.push_back(e);
      if (c && std::isfinite(c->u.mean)) {
        e_exp[k].push_back(std::abs(c->u.mean - c->experiment) / c->experiment);
        if (std::isfinite(c->paper)) e_pap[k].push_back(std::abs(c->u.mean - c->paper) / c->paper);
      }
    }
    t.rows.push_back(std::move(row));
  }
  std::vector<std::string> mre{"MRE", ""};
  for (const auto& k : keys) {
    auto mean = [](const std::vector<double>& v) {
      double sum = 0;
      for (double x : v) sum += x;
      return v.empty() ? NAN : sum / v.size();
    };
    const std::string ref_id = paper_mre_id(k);
    mre.push_back(
        fmt::format("over {} h0; S2's {:.2f} % over 4", e_exp[k].size(), paper.value(ref_id)));
    mre.push_back(fmt::format("{:.1f} % / {:.1f} %", 100 * mean(e_exp[k]), 100 * mean(e_pap[k])));
  }
  t.rows.push_back(std::move(mre));
  return t;
}

CaseResult analyse(const AnalysisInput& in) {
  CaseResult r;
  r.title = "conical_ums campaign (S2 Tables 7-8), tier " + in.tier->id;
  r.description = in.tier->description;
  const bool judged = in.param("judge_paper") != 0;
  const ReferenceValues paper =
      load_reference_values(in.campaign->folder.parent_path().parent_path() / "reference_data" /
                            in.campaign->name / "quantities.toml");

  // The conditions and their runs.
  std::vector<ConditionResult> conds;
  for (const auto& [case_id, runs] : in.case_runs) {
    const auto c = parse_condition(case_id);
    if (!c) throw InputError("conical_ums: case id '" + case_id + "' names no condition");
    ConditionResult cr;
    cr.c = *c;
    const auto& run0 = runs.front();
    const io::Case k = io::load_case_file(in.run_dirs.at(run0).parent_path() / (run0 + ".toml"));
    for (const auto& name : kRunMetrics) {
      std::vector<double> x;
      for (const auto& run : runs) {
        const CaseResult& rr = in.runs.at(run);
        if (name == "packed_pressure_drop_over_weight")
          x.push_back(packed_pressure_drop_over_weight(rr));
        else if (name == "cone_wall_load_fraction")
          x.push_back(cone_wall_load_fraction(rr, k.gas.start_time));
        else
          x.push_back(metric_or_nan(rr, name));
      }
      cr.stat[name] = stat_of(x);
      cr.seeds[name] = x;
    }
    cr.semi_analytic_ums = semi_analytic_ums(k, cr.stat["settled_bed_voidage"].mean,
                                             cr.stat["settled_bed_height"].mean, &cr.drag_scale);
    conds.push_back(std::move(cr));
  }
  std::sort(conds.begin(), conds.end(), [](const ConditionResult& a, const ConditionResult& b) {
    return std::tie(a.c.psd, a.c.bond, a.c.height_mm, a.c.cells_x, a.c.sector_deg) <
           std::tie(b.c.psd, b.c.bond, b.c.height_mm, b.c.cells_x, b.c.sector_deg);
  });

  // Per condition, beside the paper.
  Series table{"ums_table",
               {"h0 [m]", "column [1]", "u_ms [m/s]", "u_ms sd [m/s]", "experiment [m/s]",
                "paper CFD-DEM [m/s]", "error vs experiment [1]", "error vs paper [1]",
                "semi-analytic [m/s]", "seeds [1]", "u_ms ci95 [m/s]"},
               {}};
  std::map<std::string, std::vector<double>> col_err_exp, col_err_paper;
  std::map<std::string, std::string> col_label;
  std::vector<std::string> col_order;
  std::map<std::pair<std::string, int>, TableCell> cells;  // (column key, h0 [mm])
  // ASME V&V 20 per condition: u_num from the grid tier's GCI of u_ms (tier parameter
  // u_num_rel, relative), u_input the standard error of the seed mean, u_D not stated by S2.
  const auto unum_it = in.tier->params.find("u_num_rel");
  const double u_num_rel = unum_it == in.tier->params.end() ? NAN : unum_it->second;
  results::Table vv{"vv20",
                    "Validation uncertainty of u_ms (ASME V&V 20): E = S - D against u_val",
                    {"condition", "S [m/s]", "D [m/s]", "E [m/s]", "u_num [m/s]", "u_input [m/s]",
                     "u_D [m/s]", "u_val [m/s]", "|E| <= u_val"},
                    {},
                    std::isfinite(u_num_rel)
                        ? fmt::format("u_num = {:.1f} % of S: the grid tier's GCI_fine of u_ms on "
                                      "the campaign's grid (campaign.toml, params.u_num_rel); "
                                      "u_input = seed sd / sqrt(seeds); u_D: S2 states no "
                                      "uncertainty of its experiment, only that it grows with h0.",
                                      100 * u_num_rel)
                        : std::string("u_num not estimated in this tier (no params.u_num_rel); "
                                      "u_input = seed sd / sqrt(seeds); u_D: S2 states no "
                                      "uncertainty of its experiment.")};
  for (const auto& cr : conds) {
    if (cr.c.variant()) continue;  // grid- and sector-study variants: below
    const Condition& c = cr.c;
    const int hi = height_index(c.height_mm);
    const std::string tag = fmt::format("{}_h{}mm", column_key(c), c.height_mm);
    const Stat& u = cr.stat.at("u_ms_defluidization");
    const double exp = paper.value("ums_experiment", hi);
    const std::string pcol = paper_column(c);
    const double pap = pcol.empty() ? NAN : paper.value(pcol, hi);
    const double e_exp = (u.mean - exp) / exp, e_pap = (u.mean - pap) / pap;
    r.metrics.push_back(seed_ensemble(
        beside_paper("u_ms_" + tag, u.mean, exp, "m/s",
                     fmt::format("u_ms, defluidization branch; reference: the experiment (S2 "
                                 "Table 7); paper's CFD-DEM {:.3g}",
                                 pap)),
        cr.seeds.at("u_ms_defluidization")));
    r.metrics.push_back(results::info("u_ms_error_vs_experiment_" + tag, e_exp, "1",
                                      "(u_ms - experiment) / experiment"));
    {
      const Vv20 v = vv20(u.mean, exp, u_num_rel * u.mean, u.se(), NAN);
      auto shown = [](double x) {
        return std::isfinite(x) ? fmt::format("{:.3f}", x) : std::string("not estimated");
      };
      r.metrics.push_back(results::info("vv20_comparison_error_" + tag, v.comparison_error, "m/s",
                                        "ASME V&V 20: E = S - D, u_ms against the experiment"));
      if (v.contributions > 0) {  // nothing estimated: no u_val (never a NaN metric)
        r.metrics.push_back(results::info(
            "vv20_u_val_" + tag, v.u_val, "m/s",
            fmt::format("ASME V&V 20: u_val of {} contributions (u_num {}, u_input {}, u_D not "
                        "stated)",
                        v.contributions, shown(v.u_num), shown(v.u_input))));
        r.metrics.push_back(results::info("vv20_within_u_val_" + tag, v.within() ? 1 : 0, "1",
                                          "1: |E| <= u_val, the model error is not resolved"));
      }
      vv.rows.push_back({tag, fmt::format("{:.3f}", u.mean), fmt::format("{:.2f}", exp),
                         fmt::format("{:+.3f}", v.comparison_error), shown(v.u_num),
                         shown(v.u_input), "not stated", shown(v.u_val),
                         std::isfinite(v.u_val) ? (v.within() ? "yes" : "no") : "—"});
    }
    r.metrics.push_back(results::info("u_ms_error_vs_paper_" + tag, e_pap, "1",
                                      "(u_ms - paper's CFD-DEM) / paper's CFD-DEM"));
    if (u.n > 1)
      r.metrics.push_back(
          results::info("u_ms_sd_" + tag, u.sd, "m/s", "seed standard deviation of u_ms"));
    r.metrics.push_back(seed_ensemble_info("u_ms_fluidization_peak_" + tag,
                                           cr.seeds.at("u_ms_fluidization_peak"), "m/s",
                                           "fluidization branch: velocity of the pressure peak"));
    // u_mb: the seeds whose ramp reached the bubbling threshold (docs/decisions.md, "u_mb").
    const Stat& umb = cr.stat.at("u_mb");
    r.metrics.push_back(results::info("u_mb_found_" + tag, umb.n, "1",
                                      "seeds whose fluidization branch reached the bubbling "
                                      "threshold (Delta P fluctuation 5 % of W/A)"));
    if (umb.n > 0) {
      r.metrics.push_back(results::info("u_mb_" + tag, umb.mean, "m/s",
                                        "bubbling onset: Delta P fluctuation reaches 5 % of W/A"));
      r.metrics.push_back(results::info("u_mb_over_u_ms_" + tag, umb.mean / u.mean, "1",
                                        "S2: about 1.1 (0.46/0.40 and 0.49/0.45 at h0 = 2.4 cm)"));
    }
    for (const auto& [m, unit] :
         std::vector<std::pair<std::string, std::string>>{{"pressure_overshoot", "1"},
                                                          {"hysteresis_area_over_weight", "1"},
                                                          {"bed_expansion_max", "1"},
                                                          {"settled_bed_height", "m"},
                                                          {"settled_bed_voidage", "1"},
                                                          {"packed_pressure_drop_over_weight", "1"},
                                                          {"cone_wall_load_fraction", "1"}}) {
      r.metrics.push_back(seed_ensemble_info(m + "_" + tag, cr.seeds.at(m), unit, m));
    }
    r.metrics.push_back(beside_paper("settled_bulk_density_vs_paper_" + tag,
                                     cr.stat.at("settled_bulk_density").mean,
                                     paper.value("bulk_density", hi), "kg/m^3",
                                     "the settled bed's bulk density; reference: S2 Table 1"));
    r.metrics.push_back(results::info("semi_analytic_u_ms_" + tag, cr.semi_analytic_ums, "m/s",
                                      fmt::format("fixed bed at the settled voidage and height, "
                                                  "xi = {:.4g} (docs/cone-fixed-bed.md)",
                                                  cr.drag_scale)));
    r.metrics.push_back(results::info("u_ms_over_semi_analytic_" + tag,
                                      u.mean / cr.semi_analytic_ums, "1",
                                      "CFD-DEM u_ms / the semi-analytic fixed bed's"));
    const std::string key = column_key(c);
    cells[{key, c.height_mm}] = TableCell{u, exp, pap};
    if (!col_label.count(key)) col_order.push_back(key);
    col_label[key] = column_label(c);
    col_err_exp[key].push_back(std::abs(e_exp));
    if (std::isfinite(e_pap)) col_err_paper[key].push_back(std::abs(e_pap));
    table.rows.push_back({c.height_mm * 1e-3,
                          static_cast<double>(std::find(col_order.begin(), col_order.end(), key) -
                                              col_order.begin()),
                          u.mean, u.sd, exp, pap, e_exp, e_pap, cr.semi_analytic_ums,
                          static_cast<double>(u.n),
                          u.n >= 2 ? stats::t_critical(u.n - 1) * u.se() : NAN});
  }
  // MRE per column (Tables 7-8), beside the paper's own recomputed MRE.
  for (const auto& key : col_order) {
    auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v) s += x;
      return v.empty() ? NAN : s / v.size();
    };
    const double mre = mean(col_err_exp[key]);
    const bool all_four = col_err_exp[key].size() == kHeightsMm.size();
    const std::string ref_id = paper_mre_id(key);
    const double paper_mre = paper.value(ref_id) / 100.0;
    r.metrics.push_back(beside_paper(
        "mre_vs_experiment_" + key, mre, paper_mre, "1",
        fmt::format("{}: mean |u_ms - experiment| / experiment over {} h0{}; reference: the "
                    "paper's CFD-DEM's MRE over all four, recomputed",
                    col_label[key], col_err_exp[key].size(), all_four ? "" : " (not all four)")));
    r.metrics.push_back(results::info("mre_vs_paper_" + key, mean(col_err_paper[key]), "1",
                                      col_label[key] + ": mean |u_ms - paper's CFD-DEM| / paper"));
    if (all_four && judged)
      r.metrics.push_back(results::at_most(
          "max_error_vs_experiment_" + key,
          *std::max_element(col_err_exp[key].begin(), col_err_exp[key].end()), 0.05, "1",
          col_label[key] + ": the goal, u_ms within 5 % of the experiment at all four h0"));
  }

  // Calibration and prediction kept apart (issue item 6): c is fitted on the Gaussian
  // Bo_g = 25, h0 = 1.2 cm condition; every other cell is a prediction.
  if (!conds.empty()) {
    const auto& run0 = in.case_runs.at(conds.front().c.id).front();
    const io::Case k = io::load_case_file(in.run_dirs.at(run0).parent_path() / (run0 + ".toml"));
    r.metrics.push_back(results::info(
        "calibration_drag_scale_multiplier", k.gas.drag_scale_multiplier, "1",
        "FITTED: the campaign's one calibrated parameter, c of c xi(Bo_g) (bed.toml), on the "
        "Gaussian Bo_g = 25, h0 = 1.2 cm bed only"));
  }
  for (const auto& key : col_order) {
    std::vector<double> pred;
    for (int h : kHeightsMm) {
      if (key == "gauss_bo25" && h == 12) continue;  // the calibration point
      const auto it = cells.find({key, h});
      if (it != cells.end() && std::isfinite(it->second.u.mean))
        pred.push_back(std::abs(it->second.u.mean - it->second.experiment) / it->second.experiment);
    }
    if (key != "gauss_bo25" || pred.empty()) continue;
    double sum = 0;
    for (double x : pred) sum += x;
    r.metrics.push_back(results::info(
        "mre_predictions_vs_experiment_" + key, sum / pred.size(), "1",
        fmt::format("{}: MRE over the {} h0 other than the calibration point (predictions)",
                    col_label[key], pred.size())));
  }
  {
    std::vector<std::string> gauss, t8;
    for (const auto& key : col_order) {
      if (key.rfind("gauss", 0) == 0) gauss.push_back(key);
      if (key == "gauss_bo25" || key == "narrow_bo25") t8.push_back(key);
    }
    const std::string note =
        "Each cell: this campaign's u_ms on the defluidization branch (seed mean ± sd where "
        "there are several seeds), S2's CFD-DEM in brackets, then the relative errors vs the "
        "experiment and vs S2. The Gaussian Bo_g = 25, h0 = 1.2 cm cell is the calibration "
        "point (the drag multiplier is fitted there); every other cell is a prediction.";
    if (!gauss.empty())
      r.tables.push_back(tables_7_8("table7", "S2 Table 7 as simulated: Gaussian-type PSD", gauss,
                                    col_label, cells, paper, note));
    if (t8.size() == 2)
      r.tables.push_back(tables_7_8("table8",
                                    "S2 Table 8 as simulated: Gaussian-type vs narrow-cut PSD, "
                                    "Bo_g = 25",
                                    t8, col_label, cells, paper, note));
  }

  if (!vv.rows.empty()) r.tables.push_back(std::move(vv));

  // Trends (vv-plan table), on the seed means, with their resolution.
  auto find = [&](const std::string& psd, int bond, int h) -> const ConditionResult* {
    for (const auto& cr : conds)
      if (!cr.c.variant() && cr.c.psd == psd && cr.c.bond == bond && cr.c.height_mm == h)
        return &cr;
    return nullptr;
  };
  std::vector<std::pair<std::string, int>> columns;
  for (const auto& cr : conds)
    if (!cr.c.variant() && std::find(columns.begin(), columns.end(),
                                     std::make_pair(cr.c.psd, cr.c.bond)) == columns.end())
      columns.emplace_back(cr.c.psd, cr.c.bond);
  for (const auto& [psd, bond] : columns) {
    std::vector<const ConditionResult*> by_h;
    for (int h : kHeightsMm)
      if (const auto* c = find(psd, bond, h)) by_h.push_back(c);
    const std::string key = fmt::format("{}_bo{:02d}", psd, bond);
    chain_trend(by_h, "u_ms_defluidization", "ums_increases_with_h0_" + key,
                "u_ms strictly increasing in h0 (" + key + ")", judged, r);
    chain_trend(by_h, "pressure_overshoot", "overshoot_grows_with_h0_" + key,
                "pressure overshoot growing with h0 (" + key + ")", judged, r);
    chain_trend(by_h, "hysteresis_area_over_weight", "hysteresis_grows_with_h0_" + key,
                "hysteresis area growing with h0 (" + key + ")", judged, r);
  }
  for (int h : kHeightsMm) {
    std::vector<const ConditionResult*> by_bond;
    for (int bond : {5, 15, 25, 50})
      if (const auto* c = find("gauss", bond, h)) by_bond.push_back(c);
    const std::string key = fmt::format("h{}mm", h);
    chain_trend(by_bond, "u_ms_defluidization", "ums_increases_with_bond_" + key,
                "u_ms increasing in Bo_g at h0 = " + key, judged, r);
    chain_trend(by_bond, "pressure_overshoot", "overshoot_grows_with_bond_" + key,
                "pressure overshoot growing with Bo_g at h0 = " + key, judged, r);
    chain_trend(by_bond, "hysteresis_area_over_weight", "hysteresis_grows_with_bond_" + key,
                "hysteresis area growing with Bo_g at h0 = " + key, judged, r);
    const auto* g = find("gauss", 25, h);
    const auto* n = find("narrow", 25, h);
    if (g && n)
      chain_trend({g, n}, "u_ms_defluidization", "narrow_cut_above_gaussian_" + key,
                  "narrow-cut u_ms above the Gaussian's (Bo_g = 25) at h0 = " + key, judged, r);
  }

  // Grid convergence: the base grid and the -cells variants of one condition.
  std::vector<std::pair<double, double>> grid;  // (h = (cell area)^(1/2) [m], u_ms)
  for (const auto& cr : conds) {
    const Condition& c = cr.c;
    if (c.sector_deg != 0) continue;
    if (c.cells_x == 0 && !std::any_of(conds.begin(), conds.end(), [&](const ConditionResult& o) {
          return o.c.cells_x != 0 && o.c.psd == c.psd && o.c.bond == c.bond &&
                 o.c.height_mm == c.height_mm;
        }))
      continue;
    const auto& run0 = in.case_runs.at(c.id).front();
    const io::Case k = io::load_case_file(in.run_dirs.at(run0).parent_path() / (run0 + ".toml"));
    const double dx = (k.domain.max.x() - 0.0) / k.gas.cells_x;  // r: 0 .. R
    const double dy = (k.domain.max.y() - k.domain.min.y()) / k.gas.cells_y;
    grid.emplace_back(std::sqrt(dx * dy), cr.stat.at("u_ms_defluidization").mean);
  }
  if (grid.size() == 3) {
    std::sort(grid.begin(), grid.end());
    Series gs{"grid_study", {"cell size [m]", "u_ms [m/s]"}, {}};
    for (const auto& [h, u] : grid) gs.rows.push_back({h, u});
    r.series.push_back(gs);
    try {
      const auto g = analysis::grid_convergence(grid[0].first, grid[1].first, grid[2].first,
                                                grid[0].second, grid[1].second, grid[2].second);
      r.metrics.push_back(results::info("grid_observed_order", g.order, "1",
                                        "apparent order p of u_ms (Celik et al. 2008)"));
      r.metrics.push_back(results::info("grid_gci_fine", g.gci_fine, "1",
                                        "GCI of u_ms on the finest grid, 1.25 e_a / (r^p - 1)"));
      r.metrics.push_back(results::info("grid_extrapolated_u_ms", g.extrapolated, "m/s",
                                        "Richardson-extrapolated u_ms"));
      r.metrics.push_back(results::info("grid_relative_change_fine", g.approximate_error, "1",
                                        "|u_ms(fine) - u_ms(medium)| / u_ms(fine); S2 Table 6: "
                                        "5.86 % between its two finest grids"));
      r.metrics.push_back(results::info("grid_oscillatory", g.oscillatory ? 1 : 0, "1",
                                        "1: the three solutions oscillate (s < 0)"));
    } catch (const InputError& e) {
      r.metrics.push_back(results::info("grid_gci_computed", 0, "1", e.what()));
    }
  }

  // Sector study: the campaign's 90 deg sector against the -cone360 variant.
  for (const auto& full : conds) {
    if (full.c.sector_deg == 0) continue;
    const ConditionResult* sector = nullptr;
    for (const auto& o : conds)
      if (!o.c.variant() && o.c.psd == full.c.psd && o.c.bond == full.c.bond &&
          o.c.height_mm == full.c.height_mm)
        sector = &o;
    if (sector == nullptr) continue;
    for (const auto& [m, what] : std::vector<std::pair<std::string, std::string>>{
             {"packed_pressure_drop_over_weight", "packed Delta P / (W/A) at the first ramp level"},
             {"cone_wall_load_fraction", "cone wall's vertical force / bed weight, settled bed"},
             {"u_ms_defluidization", "u_ms, defluidization branch"},
             {"settled_bed_voidage", "settled bed voidage"}}) {
      const Stat& a = sector->stat.at(m);
      const Stat& b = full.stat.at(m);
      const double diff = (a.mean - b.mean) / b.mean;
      const double se = std::hypot(a.se(), b.se()) / std::abs(b.mean);
      r.metrics.push_back(results::info(
          "sector_vs_full_" + m, diff, "1",
          fmt::format("{}: (sector - full) / full; sector {:.4g} (sd {:.2g}), full cone {:.4g} "
                      "(sd {:.2g}), {} and {} seeds",
                      what, a.mean, a.sd, b.mean, b.sd, a.n, b.n)));
      r.metrics.push_back(results::info(
          "sector_vs_full_" + m + "_within_seed_spread",
          std::isfinite(se) && std::abs(diff) <= 2 * se ? 1.0 : 0.0, "1",
          fmt::format("1: |difference| within twice its standard error ({:.3g}) over the seeds",
                      2 * se)));
    }
  }

  // Figures: u_ms(h0) per column with the experiment, the paper and the semi-analytic
  // curve; the Delta P-u curves of every run.
  r.series.push_back(table);
  Series exp_s{"ums_experiment", {"h0 [m]", "u_ms [m/s]"}, {}};
  for (int k = 0; k < 4; ++k)
    exp_s.rows.push_back({kHeightsMm[k] * 1e-3, paper.value("ums_experiment", k)});
  r.series.push_back(exp_s);
  // One figure per column (PSD and Bo_g): the experiment, S2's CFD-DEM, this campaign
  // and the semi-analytic cone beside each other; all columns in one figure would be
  // sixteen lines.
  for (const auto& key : col_order) {
    Series s{"ums_" + key,
             {"h0 [m]", "campaign CFD-DEM [m/s]", "paper CFD-DEM [m/s]", "semi-analytic [m/s]",
              "campaign CFD-DEM ci95 [m/s]"},
             {}};
    bool every_point_has_seeds = true;  // error bars only where every h0 has an interval
    for (const auto& row : table.rows)
      if (col_order[static_cast<std::size_t>(row[1])] == key) {
        s.rows.push_back({row[0], row[2], row[5], row[8], row[10]});
        every_point_has_seeds = every_point_has_seeds && std::isfinite(row[10]);
      }
    r.series.push_back(s);
    results::PlotLine campaign{s.name, "h0 [m]", "campaign CFD-DEM [m/s]",
                               "this campaign's CFD-DEM", "linespoints"};
    if (every_point_has_seeds) {
      campaign.title += ", seed mean with 95 % interval";
      campaign.style = "errorbars";
      campaign.error = "campaign CFD-DEM ci95 [m/s]";
    }
    r.plots.push_back(
        {"ums_vs_h0_" + key,
         "Minimum spouting velocity vs static bed height (S2 Tables 7-8), " + col_label[key],
         "h0 [m]",
         "u_ms [m/s]",
         false,
         false,
         {{"ums_experiment", "h0 [m]", "u_ms [m/s]", "experiment (S2)", "linespoints"},
          {s.name, "h0 [m]", "paper CFD-DEM [m/s]", "S2 CFD-DEM", "linespoints"},
          campaign,
          {s.name, "h0 [m]", "semi-analytic [m/s]", "semi-analytic fixed bed", "lines"}}});
  }
  for (const auto& [run_id, run] : in.runs) {
    for (const auto& s : run.series)
      if (s.name == "ramp_curve") {
        Series copy = s;
        copy.name = "ramp_curve_" + run_id;
        r.series.push_back(copy);
        r.plots.push_back(
            {copy.name,
             "Delta P vs inlet velocity, " + run_id,
             "superficial velocity at the distributor [m/s]",
             "Delta P [Pa]",
             false,
             false,
             {{copy.name, "U [m/s]", "dP up [Pa]", "fluidization (up)", "linespoints"},
              {copy.name, "U [m/s]", "dP down [Pa]", "defluidization (down)", "linespoints"},
              {copy.name, "U [m/s]", "W/A [Pa]", "bed weight / area", "lines"}}});
      }
  }
  return r;
}

}  // namespace

FBVV_VALIDATION_CAMPAIGN("conical_ums", analyse);

}  // namespace fbvv::validation
