// Test helpers: a complete CaseResult touching every field, and a scratch folder.
#pragma once
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "results/results.hpp"

namespace fbvv::results::testing {

inline CaseResult sample_result() {
  CaseResult r;
  r.suite = "verification";
  r.case_id = "sample-case";
  r.title = "Sample case";
  r.description = "Every field of the schema, with awkward numbers.";
  r.provenance = current_provenance(sha256_hex("case"), 2);
  r.wall_time_s = 1.25;

  Metric pass_rel;
  pass_rel.name = "restitution";
  pass_rel.value = 0.1;  // not exactly representable: checks the %.17g / JSON round trip
  pass_rel.reference = 0.1 + 1e-17;
  pass_rel.tol_rel = 1e-3;
  pass_rel.unit = "1";
  pass_rel.description = "restitution coefficient vs closed form";
  r.metrics.push_back(pass_rel);

  Metric upper;
  upper.name = "duration_error";
  upper.value = 4.9406564584124654e-324;  // smallest subnormal
  upper.reference = 0.0;
  upper.tol_abs = 1e-8;
  upper.comparison = Comparison::upper;
  upper.unit = "s";
  upper.description = "an error bound";
  r.metrics.push_back(upper);

  Metric info;
  info.name = "steps";
  info.value = 12345;
  info.comparison = Comparison::info;
  info.unit = "1";
  r.metrics.push_back(info);

  Series s;
  s.name = "trajectory";
  s.columns = {"t [s]", "x [m]", "v [m/s]"};
  s.rows = {{0.0, 1.0 / 3.0, -2.5e-300},
            {1e-3, std::numeric_limits<double>::quiet_NaN(), HUGE_VAL},
            {2e-3, -HUGE_VAL, 6.02214076e23}};
  r.series.push_back(s);

  Plot p;
  p.name = "position";
  p.title = "Position over time";
  p.xlabel = "t [s]";
  p.ylabel = "x [m]";
  p.logy = true;
  p.lines.push_back({"trajectory", "t [s]", "x [m]", "DEM", "linespoints"});
  p.lines.push_back({"trajectory", "t [s]", "v [m/s]", "velocity", "points"});
  r.plots.push_back(p);
  Plot snap;  // a particle snapshot: circles with radius and colour columns
  snap.name = "snapshot";
  snap.title = "Particles";
  snap.lines.push_back(
      {"trajectory", "t [s]", "x [m]", "particles", "circles", "v [m/s]", "x [m]"});
  r.plots.push_back(snap);
  return r;
}

/// A fresh empty folder below the test temp dir, removed at destruction.
class ScratchDir {
 public:
  ScratchDir() {
    std::string tmpl = (std::filesystem::path(::testing::TempDir()) / "fbvv-test-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

}  // namespace fbvv::results::testing
