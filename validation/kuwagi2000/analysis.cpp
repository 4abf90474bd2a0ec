// kuwagi2000 campaign analysis (docs/validation-kuwagi2000.md): from the runs of the
// four cases, each with its seeds, the metrics of vv-plan.md against Kuwagi, Mikami,
// Horio 2000 — Delta P(t) trends after sintering starts (Fig. 4a; Theil-Sen slope and
// Mann-Kendall test of window means and window standard deviations, per seed and on the
// seed-mean series: seed_trend.hpp), a defluidization time per case, neck-area ordering
// (Fig. 3), contact points (Table 2), agglomerate counts (Fig. 8), bonds per particle
// (Table 3) and the wall-attached (dead-zone) fraction (Figs. 5-7) — with the paper's
// numbers from reference_data/kuwagi2000/ beside them, the ASME V&V 20 comparison of
// those numbers (vv20_table.hpp), and the combined series and figures of the report.
//
// Seed ensembles (issue 14; validation/ensemble_metrics.hpp): every per-case metric is
// the seed mean with the per-seed values as samples; an ordering statement holds on the
// seed means (as with one run) and, with several seeds, `<name>_resolved` says whether it
// holds beyond the seeds' 95 % intervals. With one run per case every metric is the
// single-run metric of before, and nothing ensemble-only is added.
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>

#include "common/error.hpp"
#include "results/metric_builders.hpp"
#include "validation/campaign.hpp"
#include "validation/ensemble_metrics.hpp"
#include "validation/kuwagi2000/pressure_drop_windows.hpp"
#include "validation/kuwagi2000/seed_trend.hpp"
#include "validation/kuwagi2000/vv20_table.hpp"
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

/// The row of `s` whose time is closest to t.
const std::vector<double>& row_at(const Series& s, double t) {
  if (s.rows.empty()) throw InputError("kuwagi2000: empty series " + s.name);
  const auto it = std::min_element(s.rows.begin(), s.rows.end(), [t](const auto& a, const auto& b) {
    return std::abs(a[0] - t) < std::abs(b[0] - t);
  });
  return *it;
}

/// The runs of a case, one per seed of the tier (its one run without seeds).
struct CaseRuns {
  std::vector<std::string> ids;
  std::vector<const CaseResult*> results;
};

CaseRuns runs_of(const AnalysisInput& in, const std::string& id) {
  const auto it = in.case_runs.find(id);
  if (it == in.case_runs.end() || it->second.empty())
    throw InputError("kuwagi2000: no run of case " + id);
  CaseRuns c;
  for (const auto& run : it->second) {
    const auto r = in.runs.find(run);
    if (r == in.runs.end()) throw InputError("kuwagi2000: no results of run " + run);
    c.ids.push_back(run);
    c.results.push_back(&r->second);
  }
  return c;
}

/// Summary of the finite seeds (mean NaN without any: no ordering holds).
stats::Summary summary_of(const std::vector<double>& seeds) {
  const FiniteSeeds f = finite_seeds(seeds);
  return f.values.empty() ? stats::Summary{0, NAN, NAN, NAN, NAN, NAN} : stats::summarize(f.values);
}

/// Every chain increasing on the means (holds) and beyond the 95 % intervals (resolved).
EnsembleOrdering all_increasing(const std::vector<std::vector<stats::Summary>>& chains) {
  EnsembleOrdering o;
  for (const auto& c : chains) {
    const EnsembleOrdering k = increasing_beyond_intervals(c);
    o.holds = o.holds && k.holds;
    o.resolved = o.resolved && k.resolved;
  }
  return o;
}

/// A paper's statement on seed ensembles: `name` on the seed means (with one run: the
/// run's), and with several seeds `<name>_resolved`, which holds only when `resolved`.
void statement(std::vector<Metric>& out, bool judged, bool ensemble, const std::string& name,
               bool holds, bool resolved, const std::string& description,
               const std::string& resolved_how) {
  out.push_back(paper_statement(judged, name, holds,
                                ensemble ? description + ", on the seed means" : description));
  if (ensemble)
    out.push_back(paper_statement(judged, name + "_resolved", holds && resolved,
                                  description + ", " + resolved_how));
}
const std::string kBeyond = "beyond the seeds' 95 % intervals";

/// The columns of `e` (but its x) appended to `combined` (same x); its line re-pointed.
results::PlotLine merge_into(Series& combined, EnsembleSeries e) {
  if (combined.columns.empty()) {
    combined.columns = {e.series.columns.front()};
    for (const auto& row : e.series.rows) combined.rows.push_back({row.front()});
  }
  for (std::size_t c = 1; c < e.series.columns.size(); ++c) {
    combined.columns.push_back(e.series.columns[c]);
    for (std::size_t k = 0; k < combined.rows.size(); ++k)
      combined.rows[k].push_back(e.series.rows[k][c]);
  }
  e.line.series = combined.name;
  return e.line;
}

/// y[s][k] = value(s, k) for each seed s and point k (the caller gives NaN where a seed has
/// no value).
template <class F>
std::vector<std::vector<double>> per_seed(std::size_t seeds, std::size_t points, F value) {
  std::vector<std::vector<double>> y(seeds, std::vector<double>(points, NAN));
  for (std::size_t s = 0; s < seeds; ++s)
    for (std::size_t k = 0; k < points; ++k) y[s][k] = value(s, k);
  return y;
}

/// The Fig. 4a trend metrics of one quantity (window means or standard deviations).
void trend_metrics(std::vector<Metric>& m, bool ensemble, const std::string& stem,
                   const std::string& id, const kuwagi2000::SeedTrend& tr,
                   const std::string& what) {
  std::vector<double> slope, p;
  int agree = 0;
  for (const auto& x : tr.per_seed) {
    slope.push_back(x.theil_sen_slope);
    p.push_back(x.p_decreasing);
    agree += (x.theil_sen_slope > 0 ? 1 : x.theil_sen_slope < 0 ? -1 : 0) == tr.sign;
  }
  m.push_back(seed_ensemble_info(
      stem + "_slope_" + id, slope, "Pa/s",
      "Theil-Sen slope of the window " + what + (stem == "dp_mean" ? " after t_s" : "")));
  m.push_back(seed_ensemble_info(
      stem + "_trend_p_" + id, p, "1",
      "Mann-Kendall p of a decrease of the window " + what + " (AR(1)-corrected)"));
  if (!ensemble) return;
  m.push_back(results::info(stem + "_slope_of_seed_mean_" + id, tr.of_seed_mean.theil_sen_slope,
                            "Pa/s",
                            "Theil-Sen slope of the seed-mean series of the window " + what));
  m.push_back(results::info(stem + "_trend_p_of_seed_mean_" + id, tr.of_seed_mean.p_decreasing, "1",
                            "Mann-Kendall p of a decrease of the seed-mean series of the window " +
                                what + " (AR(1)-corrected)"));
  m.push_back(results::info(
      stem + "_slope_sign_resolved_" + id, tr.sign_resolved ? 1 : 0, "1",
      fmt::format("1: the sign of the slope of the window {} is resolved ({} of {} seeds have "
                  "the seed-mean series' sign {:+d} and its two-sided Mann-Kendall p = {:.3g} "
                  "< 0.05); 0: it could be flipped by the noise",
                  what, agree, tr.per_seed.size(), tr.sign, tr.of_seed_mean.p_two_sided)));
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
  std::map<std::string, CaseRuns> runs;
  std::size_t seeds = 0;
  for (const auto& id : kAll) {
    runs[id] = runs_of(in, id);
    seeds = seeds == 0 ? runs[id].ids.size() : std::min(seeds, runs[id].ids.size());
  }
  const bool ensemble = seeds >= 2;  // ensemble-only metrics, tables and error bars
  auto first = [&](const std::string& id) -> const CaseResult& {
    return *runs.at(id).results.front();
  };
  auto& m = r.metrics;

  // --- Delta P(t): trends after sintering starts, and a defluidization time.
  Series dp_all{"pressure_drop_all", {"t [s]"}, {}};
  for (const auto& row : series_of(first("case1"), "pressure_drop").rows)
    dp_all.rows.push_back({row[0]});
  std::vector<double> win_t;  // the window times of the figure: case1's first seed
  std::map<std::string, std::vector<kuwagi2000::DpRun>> dp;
  std::map<std::string, stats::Summary> t_defl;
  std::map<std::string, bool> defluidized;
  for (const auto& id : kAll) {
    const CaseRuns& cr = runs.at(id);
    for (std::size_t s = 0; s < cr.ids.size(); ++s) {
      const Series& trace = series_of(*cr.results[s], "pressure_drop");
      const std::size_t c = column(trace, "pressure_drop [Pa]");
      dp_all.columns.push_back(cr.ids[s] + " [Pa]");
      for (std::size_t k = 0; k < dp_all.rows.size(); ++k)
        dp_all.rows[k].push_back(k < trace.rows.size() ? trace.rows[k][c] : NAN);
      dp[id].push_back(kuwagi2000::dp_run(trace, c, cr.ids[s], t_bubbling, ts, w));
    }
    const auto& d = dp[id];
    if (win_t.empty())
      for (const auto& x : d.front().all) win_t.push_back(x.t_mid);
    // The trend tests need every seed on the same windows.
    std::vector<double> t;
    for (const auto& x : d.front().after) t.push_back(x.t_mid);
    for (std::size_t s = 1; s < d.size(); ++s) {
      bool same = d[s].after.size() == t.size();
      for (std::size_t k = 0; same && k < t.size(); ++k)
        same = std::abs(d[s].after[k].t_mid - t[k]) < 1e-9;
      if (!same)
        throw InputError(
            fmt::format("kuwagi2000: runs {} and {} have different Delta P windows "
                        "after {} s",
                        cr.ids.front(), cr.ids[s], ts));
    }
    const auto tr_mean = kuwagi2000::seed_trend(
        t, per_seed(d.size(), t.size(), [&](auto s, auto k) { return d[s].after[k].mean; }));
    const auto tr_amp = kuwagi2000::seed_trend(
        t, per_seed(d.size(), t.size(), [&](auto s, auto k) { return d[s].after[k].std; }));
    std::vector<double> mean_after, ref_std, td;
    int found = 0;
    for (const auto& x : d) {
      mean_after.push_back(x.mean_after);
      ref_std.push_back(x.ref_std);
      td.push_back(x.t_defl);
      found += x.defluidized;
    }
    t_defl[id] = summary_of(td);
    defluidized[id] = found == static_cast<int>(d.size());
    m.push_back(seed_ensemble_info("dp_mean_after_sintering_" + id, mean_after, "Pa",
                                   "mean Delta P after sintering starts"));
    m.push_back(seed_ensemble_info("dp_std_before_sintering_" + id, ref_std, "Pa",
                                   "mean window standard deviation of Delta P, bubbling bed"));
    trend_metrics(m, ensemble, "dp_mean", id, tr_mean, "means");
    trend_metrics(m, ensemble, "dp_amplitude", id, tr_amp, "standard deviations");
    m.push_back(seed_ensemble_info(
        "t_defluidization_" + id, td, "s",
        d.size() == 1 ? (found ? "defluidization time (definition in docs)"
                               : "not defluidized by the end of the run (end time)")
                      : fmt::format("defluidization time (definition in docs); {} of {} seeds "
                                    "defluidized, the others count their end time",
                                    found, d.size())));
    if (id == "case1" || id == "case3") {
      statement(m, judged, ensemble, "dp_mean_decreases_" + id, tr_mean.decreases_on_means,
                tr_mean.decrease_resolved(),
                "Fig. 4a: the mean Delta P decreases after t_s (slope < 0, p < 0.05)",
                "resolved: every seed's slope < 0 and the seed-mean series' two-sided p < 0.05");
      statement(m, judged, ensemble, "dp_amplitude_decreases_" + id, tr_amp.decreases_on_means,
                tr_amp.decrease_resolved(),
                "Fig. 4a: the Delta P fluctuation decreases after t_s (slope < 0, p < 0.05)",
                "resolved: every seed's slope < 0 and the seed-mean series' two-sided p < 0.05");
    } else if (id == "control") {
      statement(m, judged, ensemble, "control_no_decrease",
                !tr_mean.decreases_on_means && !tr_amp.decreases_on_means,
                tr_mean.no_seed_decreases && tr_amp.no_seed_decreases,
                "no sintering: neither the mean nor the fluctuation of Delta P decreases "
                "significantly",
                "in no seed either");
    }
  }
  {
    const auto o = all_increasing({{t_defl["case3"], t_defl["case1"]}});
    statement(m, judged, ensemble, "case3_defluidizes_before_case1",
              defluidized["case3"] && o.holds, o.resolved,
              ensemble ? "Section 3.1: t_defl(Case 3) < t_defl(Case 1), Case 3 defluidized in "
                         "every seed"
                       : "Section 3.1: t_defl(Case 3) < t_defl(Case 1), Case 3 defluidized",
              kBeyond);
  }

  // --- Neck area (Fig. 3): Case 3 > Case 1 > Case 2 at every output time with necks.
  Series necks{"neck_area_all", {"t [s]", "case1 [m^2]", "case2 [m^2]", "case3 [m^2]"}, {}};
  std::vector<results::PlotLine> neck_lines;
  {
    const std::size_t c = column(series_of(first("case1"), "agglomerates"), "mean_neck_area [m^2]");
    std::map<std::string, std::vector<const Series*>> agg;
    std::size_t rows = SIZE_MAX;
    for (const auto& id : kSintering)
      for (const auto* run : runs.at(id).results) {
        agg[id].push_back(&series_of(*run, "agglomerates"));
        rows = std::min(rows, agg[id].back()->rows.size());
      }
    auto area = [&](const std::string& id) {
      return per_seed(agg[id].size(), rows, [&](auto s, auto k) { return agg[id][s]->rows[k][c]; });
    };
    std::map<std::string, std::vector<std::vector<double>>> a;
    for (const auto& id : kSintering) a[id] = area(id);
    std::vector<double> t;
    int ordered = 0, compared = 0, resolved = 0;
    for (std::size_t k = 0; k < rows; ++k) {
      t.push_back(agg["case1"].front()->rows[k][0]);
      std::map<std::string, stats::Summary> at;
      for (const auto& id : kSintering) {
        std::vector<double> x;
        for (const auto& seed : a[id]) x.push_back(seed[k]);
        at[id] = summary_of(x);
      }
      if (!ensemble)
        necks.rows.push_back({t.back(), at["case1"].mean, at["case2"].mean, at["case3"].mean});
      if (t.back() <= ts || !(at["case1"].mean > 0 && at["case2"].mean > 0 && at["case3"].mean > 0))
        continue;
      ++compared;
      const auto o = all_increasing({{at["case2"], at["case1"], at["case3"]}});
      ordered += o.holds;
      resolved += o.resolved;
    }
    const std::map<std::string, std::string> label = {{"case1", "Case 1 (smooth)"},
                                                      {"case2", "Case 2 (3 micro-contacts)"},
                                                      {"case3", "Case 3 (9 micro-contacts)"}};
    if (ensemble) {
      necks.columns.clear();
      for (const auto& id : kSintering)
        neck_lines.push_back(
            merge_into(necks, ensemble_series(id, "t [s]", t, id, "m^2", a[id], label.at(id))));
    } else {
      for (const auto& id : kSintering)
        neck_lines.push_back(
            {"neck_area_all", "t [s]", id + " [m^2]", label.at(id), "linespoints"});
    }
    m.push_back(results::info("neck_area_times_compared", compared, "1",
                              ensemble ? "output times after t_s with necks in all three cases "
                                         "(seed means)"
                                       : "output times after t_s with necks in all three cases"));
    statement(m, judged, ensemble, "neck_area_order", compared > 0 && ordered == compared,
              resolved == compared,
              fmt::format("Fig. 3: mean neck area Case 3 > 1 > 2 at every compared "
                          "time ({} of {})",
                          ordered, compared),
              fmt::format("{} at every time ({} of {})", kBeyond, resolved, compared));
  }

  // --- At the analysis time: Table 2, Fig. 8, Table 3, dead zones; per seed.
  const std::vector<std::string> kColumns = {
      "contacts_total [1]",           "contacts_sintered [1]",
      "contacts_physical_only [1]",   "true_agglomerates [1]",
      "superficial_agglomerates [1]", "mean_bonds_per_particle_3_100 [1]",
      "wall_attached_fraction [1]",   "mean_neck_area [m^2]"};
  std::map<std::string, std::map<std::string, std::vector<double>>> at;  // case, column: seeds
  for (const auto& id : kAll)
    for (const auto* run : runs.at(id).results) {
      const Series& a = series_of(*run, "agglomerates");
      const auto& row = row_at(a, t_analysis);
      for (const auto& col : kColumns) at[id][col].push_back(row[column(a, col)]);
      const double total = row[column(a, "contacts_total [1]")];
      at[id]["physical_fraction"].push_back(
          total > 0 ? row[column(a, "contacts_physical_only [1]")] / total : 0.0);
      at[id]["time"].push_back(row[0]);
    }
  m.push_back(results::info("analysis_time", at["case1"]["time"].front(), "s",
                            "output time of the agglomerate statistics (paper: 1.21 s)"));
  // The quantities with a paper value: metric stem, column, label.
  const std::vector<std::array<std::string, 3>> kPaper = {
      {"contact_points_total", "contacts_total [1]", "Table 2: total contact points"},
      {"contact_points_physical_only", "contacts_physical_only [1]",
       "Table 2: physical-only contact points"},
      {"physical_fraction", "physical_fraction", "Table 2: physical-only / total"},
      {"true_agglomerates", "true_agglomerates [1]", "Fig. 8a: number of (true) agglomerates"},
      {"mean_bonds_per_particle", "mean_bonds_per_particle_3_100 [1]",
       "Table 3: bonds per particle, agglomerates of 3-100"}};
  std::vector<kuwagi2000::PaperQuantity> vv;
  for (std::size_t k = 0; k < kSintering.size(); ++k) {
    const std::string& id = kSintering[k];
    auto paper_metric = [&](const std::array<std::string, 3>& q) {
      const double ref = paper.value(q[0], k);
      m.push_back(seed_ensemble(beside_paper(q[0] + "_" + id, 0.0, ref, "1", q[2]), at[id][q[1]]));
      vv.push_back({q[0], q[2], "1", id, at[id][q[1]], ref});
    };
    paper_metric(kPaper[0]);
    paper_metric(kPaper[1]);
    paper_metric(kPaper[2]);
    paper_metric(kPaper[3]);
    m.push_back(seed_ensemble_info("superficial_agglomerates_" + id,
                                   at[id]["superficial_agglomerates [1]"], "1",
                                   "superficial agglomerates (contacts or necks)"));
    paper_metric(kPaper[4]);
    m.push_back(seed_ensemble_info("wall_attached_fraction_" + id,
                                   at[id]["wall_attached_fraction [1]"], "1",
                                   "particles in agglomerates sintered to a wall (dead zones)"));
    for (const auto& q : {kPaper[0], kPaper[3], kPaper[4]}) {
      const double ref = paper.value(q[0], k);
      std::vector<double> distance;
      for (double sim : at[id][q[1]]) distance.push_back((sim - ref) / ref);
      m.push_back(seed_ensemble_info(q[0] + "_distance_" + id, distance, "1",
                                     "relative distance from the paper, (sim - paper) / paper"));
    }
  }
  m.push_back(seed_ensemble_info("contact_points_total_control",
                                 at["control"]["contacts_total [1]"], "1",
                                 "contact points without sintering"));
  // The orderings of Table 2, Fig. 8a and Table 3: each chain of cases increasing in the
  // column, on the seed means and beyond the seeds' 95 % intervals.
  struct TableOrdering {
    std::string column;
    std::vector<std::vector<std::string>> chains;  ///< case ids, each chain increasing
    std::string name, text;
  };
  const TableOrdering orderings[] = {
      {"contacts_total [1]",
       {{"case2", "case1", "case3"}},
       "contact_points_order",
       "Table 2: total contact points Case 2 < 1 < 3"},
      {"physical_fraction",
       {{"case1", "case2"}, {"case3", "case2"}},
       "physical_fraction_case2_highest",
       "Table 2: Case 2 has the largest physical-only fraction"},
      {"true_agglomerates [1]",
       {{"case1", "case2"}, {"case1", "case3"}},
       "agglomerates_case1_fewest",
       "Fig. 8a: Case 1 has the fewest agglomerates"},
      {"mean_bonds_per_particle_3_100 [1]",
       {{"case1", "case3"}, {"case2", "case3"}},
       "bonds_case3_highest",
       "Table 3: Case 3 has the most bonds per particle"},
  };
  for (const TableOrdering& t : orderings) {
    std::vector<std::vector<stats::Summary>> chains;
    for (const auto& chain : t.chains) {
      std::vector<stats::Summary> c;
      for (const auto& id : chain) c.push_back(summary_of(at[id][t.column]));
      chains.push_back(std::move(c));
    }
    const auto o = all_increasing(chains);
    statement(m, judged, ensemble, t.name, o.holds, o.resolved, t.text, kBeyond);
  }
  // ASME V&V 20 of the paper's numbers: only seeds give u_input, so only with seeds.
  if (ensemble) r.tables.push_back(kuwagi2000::vv20_table(vv, m));

  // --- Series and figures of the report section.
  std::vector<results::PlotLine> dp_lines;
  for (const auto& id : kAll) {
    const std::string& run_id = runs.at(id).ids.front();
    dp_lines.push_back({"pressure_drop_all", "t [s]", run_id + " [Pa]",
                        ensemble ? id + " (run " + run_id + ")" : id, "lines"});
  }
  r.series.push_back(dp_all);
  r.plots.push_back({"pressure_drop_all",
                     ensemble ? "Bed pressure drop vs time (Kuwagi Fig. 4a), the first seed of "
                                "each case"
                              : "Bed pressure drop vs time (Kuwagi Fig. 4a)",
                     "t [s]", "Delta P [Pa]", false, false, dp_lines});
  auto window_value = [&](const std::string& id, bool mean) {
    const auto& d = dp.at(id);
    return per_seed(d.size(), win_t.size(), [&](auto s, auto k) {
      return k < d[s].all.size() ? (mean ? d[s].all[k].mean : d[s].all[k].std) : NAN;
    });
  };
  if (!ensemble) {
    Series win_all{"pressure_drop_windows", {"t [s]"}, {}};
    for (double t : win_t) win_all.rows.push_back({t});
    std::vector<results::PlotLine> win_lines;
    for (const auto& id : kAll) {
      const auto mean = window_value(id, true).front(), std = window_value(id, false).front();
      win_all.columns.push_back(id + " mean [Pa]");
      win_all.columns.push_back(id + " std [Pa]");
      for (std::size_t k = 0; k < win_t.size(); ++k) {
        win_all.rows[k].push_back(mean[k]);
        win_all.rows[k].push_back(std[k]);
      }
      win_lines.push_back(
          {"pressure_drop_windows", "t [s]", id + " mean [Pa]", id + " mean", "linespoints"});
      win_lines.push_back(
          {"pressure_drop_windows", "t [s]", id + " std [Pa]", id + " std", "linespoints"});
    }
    r.series.push_back(win_all);
    r.plots.push_back(
        {"pressure_drop_windows",
         fmt::format("Delta P window means and standard deviations ({} s windows)", w), "t [s]",
         "Delta P [Pa]", false, false, win_lines});
  } else {
    for (const bool mean : {true, false}) {
      Series s{mean ? "pressure_drop_window_means" : "pressure_drop_window_stds", {}, {}};
      std::vector<results::PlotLine> lines;
      for (const auto& id : kAll)
        lines.push_back(merge_into(
            s, ensemble_series(id, "t [s]", win_t, id, "Pa", window_value(id, mean), id)));
      const std::string name = s.name;
      r.series.push_back(std::move(s));
      r.plots.push_back(
          {name,
           fmt::format("Delta P window {} ({} s windows): seed mean with 95 % interval",
                       mean ? "means" : "standard deviations (fluctuation amplitude)", w),
           "t [s]", "Delta P [Pa]", false, false, lines});
    }
  }
  r.series.push_back(necks);
  r.plots.push_back({"neck_area_all",
                     ensemble ? "Mean neck cross-section area vs time (Kuwagi Fig. 3): seed mean "
                                "with 95 % interval"
                              : "Mean neck cross-section area vs time (Kuwagi Fig. 3)",
                     "t [s]", "mean neck area [m^2]", false, true, neck_lines});
  // Figs. 5-7: the bed of each case (its first seed) at its report time, coloured by
  // true agglomerate.
  for (const auto& id : kAll) {
    std::vector<results::PlotLine> lines;
    for (const char* name : {"bed_snapshot", "domain_outline", "nozzles"}) {
      const auto& rs = first(id).series;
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
    const std::string run = ensemble ? " (run " + runs.at(id).ids.front() + ")" : "";
    if (!lines.empty())
      r.plots.push_back({id + "_bed", "Bed at the report time, " + id + run + " (Kuwagi Figs. 5-7)",
                         "x [m]", "y [m]", false, false, std::move(lines)});
  }
  // Fig. 8: the size distributions of the three cases, as written by their first seeds.
  std::vector<results::PlotLine> csd_number, csd_weight;
  for (const auto& id : kSintering) {
    for (const char* kind : {"true", "superficial"}) {
      Series s = series_of(first(id), std::string(kind) + "_agglomerate_sizes");
      s.name = id + "_" + kind + "_agglomerate_sizes";
      if (s.rows.empty()) continue;
      csd_number.push_back(
          {s.name, "size [1]", "cumulative_number_fraction [1]", id + " " + kind, "linespoints"});
      csd_weight.push_back(
          {s.name, "size [1]", "cumulative_mass_fraction [1]", id + " " + kind, "linespoints"});
      r.series.push_back(std::move(s));
    }
  }
  const std::string first_seeds = ensemble ? ", the first seed of each case" : "";
  if (!csd_number.empty()) {
    r.plots.push_back(
        {"agglomerate_sizes_number",
         "Cumulative oversize number distribution (Kuwagi Fig. 8a, report time" + first_seeds + ")",
         "particles per agglomerate", "fraction of size >= s", true, false, csd_number});
    r.plots.push_back(
        {"agglomerate_sizes_weight",
         "Cumulative oversize weight distribution (Kuwagi Fig. 8b, report time" + first_seeds + ")",
         "particles per agglomerate", "fraction of size >= s", true, false, csd_weight});
  }
  return r;
}

FBVV_VALIDATION_CAMPAIGN("kuwagi2000", analyse);

}  // namespace
}  // namespace fbvv::validation
