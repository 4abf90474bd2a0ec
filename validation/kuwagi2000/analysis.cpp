// kuwagi2000 campaign analysis (docs/validation-kuwagi2000.md): from the runs of the
// four cases, the metrics of vv-plan.md against Kuwagi, Mikami, Horio 2000 —
// Delta P(t) trends after sintering starts (Fig. 4a; Theil-Sen slope and Mann-Kendall
// test of window means and window standard deviations), a defluidization time per case,
// neck-area ordering (Fig. 3), contact points (Table 2), agglomerate counts (Fig. 8),
// bonds per particle (Table 3) and the wall-attached (dead-zone) fraction (Figs. 5-7) —
// with the paper's numbers from reference_data/kuwagi2000/ beside them, and the
// combined series and figures of the report section.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/error.hpp"
#include "results/metric_builders.hpp"
#include "solver/analysis/trend_tests.hpp"
#include "validation/campaign.hpp"
#include "validation/reference_values.hpp"
#include "validation/statement_metrics.hpp"

namespace fbvv::validation {
namespace {

using results::CaseResult;
using results::Metric;
using results::Series;

const std::vector<std::string> kSintering = {"case1", "case2", "case3"};
const std::vector<std::string> kAll = {"case1", "case2", "case3", "control"};

const Series& series_of(const CaseResult& r, const std::string& name) {
  for (const auto& s : r.series)
    if (s.name == name) return s;
  throw InputError(fmt::format("kuwagi2000: run {} has no series '{}'", r.case_id, name));
}

std::size_t column(const Series& s, const std::string& name) {
  for (std::size_t k = 0; k < s.columns.size(); ++k)
    if (s.columns[k] == name) return k;
  throw InputError(fmt::format("kuwagi2000: series {} has no column '{}'", s.name, name));
}

struct Window {
  double t_mid, mean, std;
};

/// Non-overlapping windows of width w over [t0, t1] of the samples (t, y).
std::vector<Window> windows(const Series& s, std::size_t ty, double t0, double t1, double w) {
  std::vector<Window> out;
  for (double a = t0; a + w <= t1 + 1e-9; a += w) {
    double sum = 0, sq = 0;
    int n = 0;
    for (const auto& row : s.rows)
      if (row[0] >= a - 1e-12 && row[0] < a + w - 1e-12) {
        sum += row[ty];
        sq += row[ty] * row[ty];
        ++n;
      }
    if (n < 2) continue;
    const double mean = sum / n;
    out.push_back({a + 0.5 * w, mean, std::sqrt(std::max(0.0, (sq - n * mean * mean) / (n - 1)))});
  }
  return out;
}

/// The row of `s` whose time is closest to t.
const std::vector<double>& row_at(const Series& s, double t) {
  if (s.rows.empty()) throw InputError("kuwagi2000: empty series " + s.name);
  const auto it = std::min_element(s.rows.begin(), s.rows.end(), [t](const auto& a, const auto& b) {
    return std::abs(a[0] - t) < std::abs(b[0] - t);
  });
  return *it;
}

CaseResult analyse(const AnalysisInput& in) {
  CaseResult r;
  r.title = "Kuwagi 2000 campaign, tier " + in.tier->id;
  r.description = in.tier->description;
  const double ts = in.param("sintering_start");
  const double t_bubbling = in.param("bubbling_from");
  const double t_analysis = in.param("analysis_time");
  const double w = in.param("window");
  const bool judged = in.param("judge_paper") != 0;
  const ReferenceValues paper =
      load_reference_values(in.campaign->folder.parent_path().parent_path() / "reference_data" /
                            in.campaign->name / "quantities.toml");
  auto run = [&](const std::string& id) -> const CaseResult& {
    const auto it = in.runs.find(id);
    if (it == in.runs.end()) throw InputError("kuwagi2000: no run of case " + id);
    return it->second;
  };

  // --- Delta P(t): trends after sintering starts, and a defluidization time.
  Series dp_all{"pressure_drop_all", {"t [s]"}, {}};
  Series win_all{"pressure_drop_windows", {"t [s]"}, {}};
  std::map<std::string, double> t_defl;
  std::map<std::string, bool> defluidized;
  bool first = true;
  for (const auto& id : kAll) {
    const Series& dp = series_of(run(id), "pressure_drop");
    const std::size_t c = column(dp, "pressure_drop [Pa]");
    dp_all.columns.push_back(id + " [Pa]");
    win_all.columns.push_back(id + " mean [Pa]");
    win_all.columns.push_back(id + " std [Pa]");
    if (first) {
      for (const auto& row : dp.rows) dp_all.rows.push_back({row[0]});
    }
    for (std::size_t k = 0; k < dp_all.rows.size(); ++k)
      dp_all.rows[k].push_back(k < dp.rows.size() ? dp.rows[k][c] : NAN);
    const double t_end = dp.rows.empty() ? 0 : dp.rows.back()[0];
    const auto before = windows(dp, c, t_bubbling, ts, w);
    const auto after = windows(dp, c, ts, t_end, w);
    if (first) {
      for (const auto& x : windows(dp, c, t_bubbling, t_end, w)) win_all.rows.push_back({x.t_mid});
      first = false;
    }
    const auto all = windows(dp, c, t_bubbling, t_end, w);
    for (std::size_t k = 0; k < win_all.rows.size(); ++k) {
      win_all.rows[k].push_back(k < all.size() ? all[k].mean : NAN);
      win_all.rows[k].push_back(k < all.size() ? all[k].std : NAN);
    }
    if (after.size() < 4)
      throw InputError(
          fmt::format("kuwagi2000: case {} has {} Delta P windows after {} s; the "
                      "trend tests need >= 4 (shorten params.window)",
                      id, after.size(), ts));
    std::vector<double> t, mean, amp;
    for (const auto& x : after) {
      t.push_back(x.t_mid);
      mean.push_back(x.mean);
      amp.push_back(x.std);
    }
    const auto mk_mean = analysis::mann_kendall(t, mean);
    const auto mk_amp = analysis::mann_kendall(t, amp);
    const double ref_std = [&] {
      double s = 0;
      for (const auto& x : before) s += x.std;
      return before.empty() ? NAN : s / before.size();
    }();
    // t_defl: the start of the first window after t_s from which every later window's
    // Delta P standard deviation stays below half the bubbling bed's (before t_s).
    double td = t_end;
    bool found = false;
    for (std::size_t k = 0; k < after.size(); ++k) {
      bool quiet = std::isfinite(ref_std);
      for (std::size_t m = k; m < after.size() && quiet; ++m) quiet = after[m].std < 0.5 * ref_std;
      if (quiet) {
        td = after[k].t_mid - 0.5 * w;
        found = true;
        break;
      }
    }
    t_defl[id] = td;
    defluidized[id] = found;
    r.metrics.push_back(results::info("dp_mean_after_sintering_" + id,
                                      std::accumulate(mean.begin(), mean.end(), 0.0) / mean.size(),
                                      "Pa", "mean Delta P after sintering starts"));
    r.metrics.push_back(results::info("dp_std_before_sintering_" + id, ref_std, "Pa",
                                      "mean window standard deviation of Delta P, bubbling bed"));
    r.metrics.push_back(results::info("dp_mean_slope_" + id, mk_mean.theil_sen_slope, "Pa/s",
                                      "Theil-Sen slope of the window means after t_s"));
    r.metrics.push_back(results::info("dp_mean_trend_p_" + id, mk_mean.p_decreasing, "1",
                                      "Mann-Kendall p of a decrease of the window means "
                                      "(AR(1)-corrected)"));
    r.metrics.push_back(results::info("dp_amplitude_slope_" + id, mk_amp.theil_sen_slope, "Pa/s",
                                      "Theil-Sen slope of the window standard deviations"));
    r.metrics.push_back(results::info("dp_amplitude_trend_p_" + id, mk_amp.p_decreasing, "1",
                                      "Mann-Kendall p of a decrease of the window standard "
                                      "deviations (AR(1)-corrected)"));
    r.metrics.push_back(results::info("t_defluidization_" + id, td, "s",
                                      found ? "defluidization time (definition in docs)"
                                            : "not defluidized by the end of the run (end time)"));
    const bool mean_down = mk_mean.theil_sen_slope < 0 && mk_mean.p_decreasing < 0.05;
    const bool amp_down = mk_amp.theil_sen_slope < 0 && mk_amp.p_decreasing < 0.05;
    if (id == "case1" || id == "case3") {
      r.metrics.push_back(
          paper_statement(judged, "dp_mean_decreases_" + id, mean_down,
                          "Fig. 4a: the mean Delta P decreases after t_s (slope < 0, p < 0.05)"));
      r.metrics.push_back(paper_statement(judged, "dp_amplitude_decreases_" + id, amp_down,
                                          "Fig. 4a: the Delta P fluctuation decreases after t_s "
                                          "(slope < 0, p < 0.05)"));
    } else if (id == "control") {
      r.metrics.push_back(
          paper_statement(judged, "control_no_decrease", !mean_down && !amp_down,
                          "no sintering: neither the mean nor the fluctuation of Delta P "
                          "decreases significantly"));
    }
  }
  r.metrics.push_back(
      paper_statement(judged, "case3_defluidizes_before_case1",
                      defluidized["case3"] && t_defl["case3"] < t_defl["case1"],
                      "Section 3.1: t_defl(Case 3) < t_defl(Case 1), Case 3 defluidized"));

  // --- Neck area (Fig. 3): Case 3 > Case 1 > Case 2 at every output time with necks.
  Series necks{"neck_area_all", {"t [s]", "case1 [m^2]", "case2 [m^2]", "case3 [m^2]"}, {}};
  {
    const Series& a1 = series_of(run("case1"), "agglomerates");
    const Series& a2 = series_of(run("case2"), "agglomerates");
    const Series& a3 = series_of(run("case3"), "agglomerates");
    const std::size_t c = column(a1, "mean_neck_area [m^2]");
    int ordered = 0, compared = 0;
    for (std::size_t k = 0; k < a1.rows.size() && k < a2.rows.size() && k < a3.rows.size(); ++k) {
      const double t = a1.rows[k][0], x1 = a1.rows[k][c], x2 = a2.rows[k][c], x3 = a3.rows[k][c];
      necks.rows.push_back({t, x1, x2, x3});
      if (t <= ts || !(x1 > 0 && x2 > 0 && x3 > 0)) continue;
      ++compared;
      ordered += x3 > x1 && x1 > x2;
    }
    r.metrics.push_back(results::info("neck_area_times_compared", compared, "1",
                                      "output times after t_s with necks in all three cases"));
    r.metrics.push_back(
        paper_statement(judged, "neck_area_order", compared > 0 && ordered == compared,
                        fmt::format("Fig. 3: mean neck area Case 3 > 1 > 2 at every compared "
                                    "time ({} of {})",
                                    ordered, compared)));
  }

  // --- At the analysis time: Table 2, Fig. 8, Table 3, dead zones.
  std::map<std::string, std::map<std::string, double>> at;
  for (const auto& id : kAll) {
    const Series& a = series_of(run(id), "agglomerates");
    const auto& row = row_at(a, t_analysis);
    for (const char* col : {"contacts_total [1]", "contacts_sintered [1]",
                            "contacts_physical_only [1]", "true_agglomerates [1]",
                            "superficial_agglomerates [1]", "mean_bonds_per_particle_3_100 [1]",
                            "wall_attached_fraction [1]", "mean_neck_area [m^2]"})
      at[id][col] = row[column(a, col)];
    at[id]["time"] = row[0];
  }
  r.metrics.push_back(results::info("analysis_time", at["case1"]["time"], "s",
                                    "output time of the agglomerate statistics (paper: 1.21 s)"));
  for (std::size_t k = 0; k < kSintering.size(); ++k) {
    const std::string& id = kSintering[k];
    const double total = at[id]["contacts_total [1]"], phys = at[id]["contacts_physical_only [1]"];
    auto& m = r.metrics;
    m.push_back(beside_paper("contact_points_total_" + id, total,
                             paper.value("contact_points_total", k), "1",
                             "Table 2: total contact points"));
    m.push_back(beside_paper("contact_points_physical_only_" + id, phys,
                             paper.value("contact_points_physical_only", k), "1",
                             "Table 2: physical-only contact points"));
    m.push_back(beside_paper("physical_fraction_" + id, total > 0 ? phys / total : 0.0,
                             paper.value("physical_fraction", k), "1",
                             "Table 2: physical-only / total"));
    m.push_back(beside_paper("true_agglomerates_" + id, at[id]["true_agglomerates [1]"],
                             paper.value("true_agglomerates", k), "1",
                             "Fig. 8a: number of (true) agglomerates"));
    m.push_back(results::info("superficial_agglomerates_" + id,
                              at[id]["superficial_agglomerates [1]"], "1",
                              "superficial agglomerates (contacts or necks)"));
    m.push_back(beside_paper("mean_bonds_per_particle_" + id,
                             at[id]["mean_bonds_per_particle_3_100 [1]"],
                             paper.value("mean_bonds_per_particle", k), "1",
                             "Table 3: bonds per particle, agglomerates of 3-100"));
    m.push_back(results::info("wall_attached_fraction_" + id, at[id]["wall_attached_fraction [1]"],
                              "1", "particles in agglomerates sintered to a wall (dead zones)"));
    for (const char* q : {"contact_points_total", "true_agglomerates", "mean_bonds_per_particle"}) {
      const double sim = q == std::string("contact_points_total") ? total
                         : q == std::string("true_agglomerates")
                             ? at[id]["true_agglomerates [1]"]
                             : at[id]["mean_bonds_per_particle_3_100 [1]"];
      const double ref = paper.value(q, k);
      m.push_back(results::info(std::string(q) + "_distance_" + id, (sim - ref) / ref, "1",
                                "relative distance from the paper, (sim - paper) / paper"));
    }
  }
  r.metrics.push_back(results::info("contact_points_total_control",
                                    at["control"]["contacts_total [1]"], "1",
                                    "contact points without sintering"));
  auto v = [&](const std::string& id, const char* col) { return at[id][col]; };
  r.metrics.push_back(
      paper_statement(judged, "contact_points_order",
                      v("case2", "contacts_total [1]") < v("case1", "contacts_total [1]") &&
                          v("case1", "contacts_total [1]") < v("case3", "contacts_total [1]"),
                      "Table 2: total contact points Case 2 < 1 < 3"));
  auto frac = [&](const std::string& id) {
    const double t = v(id, "contacts_total [1]");
    return t > 0 ? v(id, "contacts_physical_only [1]") / t : 0.0;
  };
  r.metrics.push_back(
      paper_statement(judged, "physical_fraction_case2_highest",
                      frac("case2") > frac("case1") && frac("case2") > frac("case3"),
                      "Table 2: Case 2 has the largest physical-only fraction"));
  r.metrics.push_back(
      paper_statement(judged, "agglomerates_case1_fewest",
                      v("case1", "true_agglomerates [1]") < v("case2", "true_agglomerates [1]") &&
                          v("case1", "true_agglomerates [1]") < v("case3", "true_agglomerates [1]"),
                      "Fig. 8a: Case 1 has the fewest agglomerates"));
  r.metrics.push_back(paper_statement(judged, "bonds_case3_highest",
                                      v("case3", "mean_bonds_per_particle_3_100 [1]") >
                                              v("case1", "mean_bonds_per_particle_3_100 [1]") &&
                                          v("case3", "mean_bonds_per_particle_3_100 [1]") >
                                              v("case2", "mean_bonds_per_particle_3_100 [1]"),
                                      "Table 3: Case 3 has the most bonds per particle"));

  // --- Series and figures of the report section.
  r.series.push_back(dp_all);
  r.series.push_back(win_all);
  r.series.push_back(necks);
  std::vector<results::PlotLine> dp_lines, win_lines;
  for (const auto& id : kAll) {
    dp_lines.push_back({"pressure_drop_all", "t [s]", id + " [Pa]", id, "lines"});
    win_lines.push_back(
        {"pressure_drop_windows", "t [s]", id + " mean [Pa]", id + " mean", "linespoints"});
    win_lines.push_back(
        {"pressure_drop_windows", "t [s]", id + " std [Pa]", id + " std", "linespoints"});
  }
  r.plots.push_back({"pressure_drop_all", "Bed pressure drop vs time (Kuwagi Fig. 4a)", "t [s]",
                     "Delta P [Pa]", false, false, dp_lines});
  r.plots.push_back({"pressure_drop_windows",
                     fmt::format("Delta P window means and standard deviations ({} s windows)", w),
                     "t [s]", "Delta P [Pa]", false, false, win_lines});
  r.plots.push_back(
      {"neck_area_all",
       "Mean neck cross-section area vs time (Kuwagi Fig. 3)",
       "t [s]",
       "mean neck area [m^2]",
       false,
       true,
       {{"neck_area_all", "t [s]", "case1 [m^2]", "Case 1 (smooth)", "linespoints"},
        {"neck_area_all", "t [s]", "case2 [m^2]", "Case 2 (3 micro-contacts)", "linespoints"},
        {"neck_area_all", "t [s]", "case3 [m^2]", "Case 3 (9 micro-contacts)", "linespoints"}}});
  // Figs. 5-7: the bed of each case at its report time, coloured by true agglomerate.
  for (const auto& id : kAll) {
    std::vector<results::PlotLine> lines;
    for (const char* name : {"bed_snapshot", "domain_outline", "nozzles"}) {
      const auto& rs = run(id).series;
      const auto it =
          std::find_if(rs.begin(), rs.end(), [&](const Series& x) { return x.name == name; });
      if (it == rs.end()) continue;
      Series s = *it;
      s.name = id + "_" + name;
      if (std::string(name) == "bed_snapshot")
        lines.push_back({s.name, "x [m]", "y [m]", id + " particles (colour: true agglomerate)",
                         "circles", "r [m]", "true_agglomerate [1]"});
      else
        lines.push_back({s.name, "x [m]", "y [m]", name, "lines"});
      r.series.push_back(std::move(s));
    }
    if (!lines.empty())
      r.plots.push_back({id + "_bed", "Bed at the report time, " + id + " (Kuwagi Figs. 5-7)",
                         "x [m]", "y [m]", false, false, std::move(lines)});
  }
  // Fig. 8: the size distributions of the three cases, as written by their runs.
  std::vector<results::PlotLine> csd_number, csd_weight;
  for (const auto& id : kSintering) {
    for (const char* kind : {"true", "superficial"}) {
      Series s = series_of(run(id), std::string(kind) + "_agglomerate_sizes");
      s.name = id + "_" + kind + "_agglomerate_sizes";
      if (s.rows.empty()) continue;
      csd_number.push_back(
          {s.name, "size [1]", "cumulative_number_fraction [1]", id + " " + kind, "linespoints"});
      csd_weight.push_back(
          {s.name, "size [1]", "cumulative_mass_fraction [1]", id + " " + kind, "linespoints"});
      r.series.push_back(std::move(s));
    }
  }
  if (!csd_number.empty()) {
    r.plots.push_back({"agglomerate_sizes_number",
                       "Cumulative oversize number distribution (Kuwagi Fig. 8a, report time)",
                       "particles per agglomerate", "fraction of size >= s", true, false,
                       csd_number});
    r.plots.push_back({"agglomerate_sizes_weight",
                       "Cumulative oversize weight distribution (Kuwagi Fig. 8b, report time)",
                       "particles per agglomerate", "fraction of size >= s", true, false,
                       csd_weight});
  }
  return r;
}

FBVV_VALIDATION_CAMPAIGN("kuwagi2000", analyse);

}  // namespace
}  // namespace fbvv::validation
