// The gate's baseline file (see baseline.hpp).
#include "reports/baseline.hpp"

#include <ctime>
#include <set>

#include "common/error.hpp"
#include "results/atomic_dir.hpp"
#include "results/bounded_file_read.hpp"
#include "results/metric_samples.hpp"
#include "results/provenance_json.hpp"
#include "results/strict_json.hpp"

namespace fbvv::report {
namespace fs = std::filesystem;
using results::Json;

std::string metric_key(const results::CaseResult& r, const results::Metric& m) {
  return r.suite + "/" + r.case_id + "/" + m.name;
}

std::vector<results::CaseResult> load_candidate(const fs::path& dir) {
  const auto dirs = results::find_case_dirs(dir);
  if (dirs.empty()) throw InputError("no case results (metrics.json) below '" + dir.string() + "'");
  std::vector<results::CaseResult> out;
  std::set<std::string> seen;
  for (const auto& d : dirs) {
    out.push_back(results::read_case_result(d));
    const std::string id = out.back().suite + "/" + out.back().case_id;
    if (!seen.insert(id).second)
      throw InputError("two results of the same case '" + id + "' below '" + dir.string() +
                       "' (second one in '" + d.string() + "')");
  }
  return out;
}

Baseline baseline_from(const std::vector<results::CaseResult>& candidate) {
  Baseline b;
  b.created_utc = results::utc_now_iso8601();
  for (const auto& r : candidate) {
    b.provenance[r.suite + "/" + r.case_id] = results::provenance_to_json(r.provenance);
    for (const auto& m : r.metrics) b.metrics[metric_key(r, m)] = {m.value, m.unit, m.samples};
  }
  return b;
}

std::string baseline_json(const Baseline& b) {
  Json j = Json::object();
  j["schema"] = baseline_schema;
  j["created_utc"] = b.created_utc;
  j["provenance"] = b.provenance;
  j["metrics"] = Json::object();
  for (const auto& [key, v] : b.metrics) {
    Json e = Json::object();
    e["value"] = results::encode_number(v.value);
    e["unit"] = v.unit;
    if (!v.samples.empty()) e["samples"] = results::metric_samples_json(v.samples);
    j["metrics"][key] = std::move(e);
  }
  return j.dump(2) + "\n";
}

void write_baseline(const Baseline& b, const fs::path& file) {
  results::write_file_atomically(file, baseline_json(b));
}

Baseline read_baseline(const fs::path& file) {
  const std::string name = file.string();
  auto fail = [&](const std::string& key, const std::string& problem) {
    throw InputError(name + ": key '" + key + "': " + problem);
  };
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(file, ec)))
    throw InputError("cannot read the baseline '" + name +
                     "': no such file (create one with fbvv gate --update-baseline)");
  const Json j = results::parse_json_strict(
      results::read_regular_file(file, results::max_baseline_bytes, "the baseline"), name);
  if (!j.is_object()) throw InputError(name + ": expected a JSON object at the top");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "schema" && it.key() != "created_utc" && it.key() != "provenance" &&
        it.key() != "metrics")
      fail(it.key(), "unknown key");
  for (const char* k : {"schema", "created_utc", "provenance", "metrics"})
    if (!j.contains(k)) fail(k, "missing");
  if (!j["schema"].is_string() || j["schema"] != baseline_schema)
    fail("schema", std::string("expected \"") + baseline_schema + "\"");
  if (!j["created_utc"].is_string()) fail("created_utc", "expected a string");
  if (!j["provenance"].is_object()) fail("provenance", "expected an object");
  if (!j["metrics"].is_object()) fail("metrics", "expected an object");

  Baseline b;
  b.created_utc = j["created_utc"].get<std::string>();
  b.provenance = j["provenance"];
  for (auto it = j["metrics"].begin(); it != j["metrics"].end(); ++it) {
    const std::string key = "metrics." + it.key();
    const auto first = it.key().find('/');
    if (first == std::string::npos || it.key().rfind('/') == first)
      fail(key, "a metric key is \"<suite>/<case>/<metric>\"");
    const Json& e = it.value();
    if (!e.is_object()) fail(key, "expected an object {value, unit[, samples]}");
    for (auto f = e.begin(); f != e.end(); ++f)
      if (f.key() != "value" && f.key() != "unit" && f.key() != "samples")
        fail(key + "." + f.key(), "unknown key");
    if (!e.contains("value")) fail(key + ".value", "missing");
    if (!e.contains("unit")) fail(key + ".unit", "missing");
    const auto value = results::decode_number(e["value"]);
    if (!value) fail(key + ".value", "expected a number or \"nan\", \"inf\", \"-inf\"");
    if (!e["unit"].is_string()) fail(key + ".unit", "expected a string");
    std::vector<double> samples;
    if (e.contains("samples"))
      samples = results::read_metric_samples(e["samples"], name, key + ".samples", it.key());
    b.metrics[it.key()] = {*value, e["unit"].get<std::string>(), std::move(samples)};
  }
  return b;
}

}  // namespace fbvv::report
