// Reading and writing one case's results: <dir>/metrics.json and <dir>/series/*.csv
// (docs/metrics.md). Writes are atomic (atomic_dir.hpp); reads are strict: any
// missing field, wrong type, unknown key, out-of-range number or inconsistency is an
// InputError naming the file and the key, and only regular files inside the case folder
// within the size and row limits are read (bounded_file_read.hpp).
#include <initializer_list>

#include "common/error.hpp"
#include "results/atomic_dir.hpp"
#include "results/bounded_file_read.hpp"
#include "results/json_number.hpp"
#include "results/metric_samples.hpp"
#include "results/provenance_json.hpp"
#include "results/results.hpp"
#include "results/series_csv.hpp"
#include "results/strict_json.hpp"
#include "results/validate.hpp"

namespace fbvv::results {
namespace fs = std::filesystem;

Json provenance_to_json(const Provenance& p) {
  Json j = Json::object();
  j["git_commit"] = p.git_commit;
  j["compiler"] = p.compiler;
  j["cxx_flags"] = p.cxx_flags;
  j["build_type"] = p.build_type;
  j["fbvv_version"] = p.fbvv_version;
  j["date_utc"] = p.date_utc;
  j["host"] = p.host;
  j["case_sha256"] = p.case_sha256;
  j["threads"] = p.threads;
  return j;
}

namespace {

Json to_json(const CaseResult& r) {
  Json j = Json::object();
  j["schema"] = schema_version;
  j["suite"] = r.suite;
  j["case"] = r.case_id;
  j["title"] = r.title;
  j["description"] = r.description;
  j["provenance"] = provenance_to_json(r.provenance);
  j["wall_time_s"] = encode_number(r.wall_time_s);
  j["metrics"] = Json::array();
  for (const auto& m : r.metrics) {
    Json jm = Json::object();
    jm["name"] = m.name;
    jm["value"] = encode_number(m.value);
    jm["unit"] = m.unit;
    jm["reference"] = m.reference ? encode_number(*m.reference) : Json(nullptr);
    jm["tol_abs"] = encode_number(m.tol_abs);
    jm["tol_rel"] = encode_number(m.tol_rel);
    jm["comparison"] = to_string(m.comparison);
    jm["verdict"] = to_string(m.verdict());
    jm["description"] = m.description;
    if (!m.samples.empty()) jm["samples"] = metric_samples_json(m.samples);
    j["metrics"].push_back(std::move(jm));
  }
  j["series"] = Json::array();
  for (const auto& s : r.series) {
    Json js = Json::object();
    js["name"] = s.name;
    js["file"] = "series/" + s.name + ".csv";
    js["columns"] = s.columns;
    j["series"].push_back(std::move(js));
  }
  j["plots"] = Json::array();
  for (const auto& p : r.plots) {
    Json jp = Json::object();
    jp["name"] = p.name;
    jp["title"] = p.title;
    jp["xlabel"] = p.xlabel;
    jp["ylabel"] = p.ylabel;
    jp["logx"] = p.logx;
    jp["logy"] = p.logy;
    jp["lines"] = Json::array();
    for (const auto& l : p.lines) {
      Json jl = Json::object();
      jl["series"] = l.series;
      jl["x"] = l.x;
      jl["y"] = l.y;
      jl["title"] = l.title;
      jl["style"] = l.style;
      if (!l.radius.empty()) jl["radius"] = l.radius;
      if (!l.color.empty()) jl["color"] = l.color;
      if (!l.value.empty()) jl["value"] = l.value;
      if (!l.error.empty()) jl["error"] = l.error;
      jp["lines"].push_back(std::move(jl));
    }
    j["plots"].push_back(std::move(jp));
  }
  if (!r.tables.empty()) {
    j["tables"] = Json::array();
    for (const auto& t : r.tables) {
      Json jt = Json::object();
      jt["name"] = t.name;
      jt["title"] = t.title;
      jt["columns"] = t.columns;
      jt["rows"] = t.rows;
      jt["note"] = t.note;
      j["tables"].push_back(std::move(jt));
    }
  }
  return j;
}

/// Strict typed access to a parsed metrics.json; every error names file and key.
class StrictReader {
 public:
  explicit StrictReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(file_ + ": key '" + key + "': " + problem);
  }

  const Json& field(const Json& obj, const std::string& prefix, const char* name) const {
    const auto it = obj.find(name);
    if (it == obj.end()) fail(join(prefix, name), "missing");
    return *it;
  }

  void only_keys(const Json& obj, const std::string& prefix,
                 std::initializer_list<const char*> allowed) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool known = false;
      for (const char* a : allowed) known = known || it.key() == a;
      if (!known) fail(join(prefix, it.key().c_str()), "unknown key");
    }
  }

  const Json& object(const Json& obj, const std::string& prefix, const char* name) const {
    const Json& v = field(obj, prefix, name);
    if (!v.is_object()) fail(join(prefix, name), "expected an object, got " + kind(v));
    return v;
  }

  const Json& array(const Json& obj, const std::string& prefix, const char* name) const {
    const Json& v = field(obj, prefix, name);
    if (!v.is_array()) fail(join(prefix, name), "expected an array, got " + kind(v));
    return v;
  }

  std::string string(const Json& obj, const std::string& prefix, const char* name) const {
    const Json& v = field(obj, prefix, name);
    if (!v.is_string()) fail(join(prefix, name), "expected a string, got " + kind(v));
    return v.get<std::string>();
  }

  bool boolean(const Json& obj, const std::string& prefix, const char* name) const {
    const Json& v = field(obj, prefix, name);
    if (!v.is_boolean()) fail(join(prefix, name), "expected true or false, got " + kind(v));
    return v.get<bool>();
  }

  int integer(const Json& obj, const std::string& prefix, const char* name) const {
    const Json& v = field(obj, prefix, name);
    if (!v.is_number_integer()) fail(join(prefix, name), "expected an integer, got " + kind(v));
    const auto x = v.get<long long>();
    if (x < 1 || x > 1'000'000) fail(join(prefix, name), "out of range");
    return static_cast<int>(x);
  }

  double number(const Json& v, const std::string& key) const {
    const auto x = decode_number(v);
    if (!x) fail(key, "expected a number or \"nan\", \"inf\", \"-inf\", got " + kind(v));
    return *x;
  }

  double number(const Json& obj, const std::string& prefix, const char* name) const {
    return number(field(obj, prefix, name), join(prefix, name));
  }

  static std::string join(const std::string& prefix, const char* name) {
    return prefix.empty() ? std::string(name) : prefix + "." + name;
  }

  static std::string kind(const Json& v) {
    if (v.is_string()) {
      std::string s = v.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 40) + "...";
      return "the string \"" + s + "\"";
    }
    return v.type_name();
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

Metric read_metric(const StrictReader& rd, const Json& jm, const std::string& key) {
  if (!jm.is_object()) rd.fail(key, "expected an object, got " + StrictReader::kind(jm));
  rd.only_keys(jm, key,
               {"name", "value", "unit", "reference", "tol_abs", "tol_rel", "comparison", "verdict",
                "description", "samples"});
  Metric m;
  m.name = rd.string(jm, key, "name");
  m.value = rd.number(jm, key, "value");
  m.unit = rd.string(jm, key, "unit");
  const Json& ref = rd.field(jm, key, "reference");
  if (!ref.is_null()) m.reference = rd.number(ref, key + ".reference");
  m.tol_abs = rd.number(jm, key, "tol_abs");
  m.tol_rel = rd.number(jm, key, "tol_rel");
  const std::string cmp = rd.string(jm, key, "comparison");
  try {
    m.comparison = comparison_from_string(cmp);
  } catch (const InputError& e) {
    rd.fail(key + ".comparison", e.what());
  }
  m.description = rd.string(jm, key, "description");
  if (jm.contains("samples"))
    m.samples = read_metric_samples(jm.at("samples"), rd.file(), key + ".samples", m.name);
  // The stored verdict must be the one the documented rules give: a file claiming
  // "pass" for a NaN or out-of-tolerance value is rejected, never believed.
  const std::string stored = rd.string(jm, key, "verdict");
  if (stored != "pass" && stored != "fail" && stored != "info")
    rd.fail(key + ".verdict", "unknown verdict '" + stored + "' (allowed: pass, fail, info)");
  const std::string computed = to_string(m.verdict());
  if (stored != computed)
    rd.fail(key + ".verdict", "says '" + stored +
                                  "' but value, reference, tolerances and "
                                  "comparison give '" +
                                  computed + "'");
  return m;
}

}  // namespace

void write_case_result(const CaseResult& result, const fs::path& dir) {
  validate_case_result(result, "result '" + result.suite + "/" + result.case_id + "'");
  std::string json_text;
  try {
    json_text = to_json(result).dump(2) + "\n";
  } catch (const nlohmann::json::exception& e) {
    throw InputError("result '" + result.suite + "/" + result.case_id +
                     "': cannot be written as JSON (strings must be UTF-8): " + e.what());
  }
  const fs::path staged = staging_sibling(dir);
  std::error_code ec;
  fs::remove_all(staged, ec);
  try {
    fs::create_directories(staged, ec);
    if (ec) throw InputError("cannot create '" + staged.string() + "': " + ec.message());
    if (!result.series.empty()) {
      fs::create_directories(staged / "series", ec);
      if (ec) throw InputError("cannot create '" + (staged / "series").string() + "'");
      for (const auto& s : result.series)
        write_file_durably(staged / "series" / (s.name + ".csv"), format_series_csv(s));
    }
    write_file_durably(staged / "metrics.json", json_text);  // last: the folder is complete
    replace_with_staged(staged, dir);
  } catch (...) {
    fs::remove_all(staged, ec);
    throw;
  }
}

CaseResult read_case_result(const fs::path& dir) {
  const fs::path path = dir / "metrics.json";
  const StrictReader rd(path.string());
  const Json j = parse_json_strict(
      read_file_inside(dir, "metrics.json", max_metrics_json_bytes, "the results file"),
      path.string());
  if (!j.is_object()) throw InputError(path.string() + ": expected a JSON object at the top");
  rd.only_keys(j, "",
               {"schema", "suite", "case", "title", "description", "provenance", "wall_time_s",
                "metrics", "series", "plots", "tables"});
  const std::string schema = rd.string(j, "", "schema");
  if (schema != schema_version)
    rd.fail("schema", "'" + schema + "' is not supported (expected '" + schema_version + "')");

  CaseResult r;
  r.suite = rd.string(j, "", "suite");
  r.case_id = rd.string(j, "", "case");
  r.title = rd.string(j, "", "title");
  r.description = rd.string(j, "", "description");

  const Json& jp = rd.object(j, "", "provenance");
  rd.only_keys(jp, "provenance",
               {"git_commit", "compiler", "cxx_flags", "build_type", "fbvv_version", "date_utc",
                "host", "case_sha256", "threads"});
  Provenance& p = r.provenance;
  p.git_commit = rd.string(jp, "provenance", "git_commit");
  p.compiler = rd.string(jp, "provenance", "compiler");
  p.cxx_flags = rd.string(jp, "provenance", "cxx_flags");
  p.build_type = rd.string(jp, "provenance", "build_type");
  p.fbvv_version = rd.string(jp, "provenance", "fbvv_version");
  p.date_utc = rd.string(jp, "provenance", "date_utc");
  p.host = rd.string(jp, "provenance", "host");
  p.case_sha256 = rd.string(jp, "provenance", "case_sha256");
  p.threads = rd.integer(jp, "provenance", "threads");

  r.wall_time_s = rd.number(j, "", "wall_time_s");

  const Json& jms = rd.array(j, "", "metrics");
  for (std::size_t i = 0; i < jms.size(); ++i)
    r.metrics.push_back(read_metric(rd, jms[i], "metrics[" + std::to_string(i) + "]"));

  const Json& jss = rd.array(j, "", "series");
  for (std::size_t i = 0; i < jss.size(); ++i) {
    const std::string key = "series[" + std::to_string(i) + "]";
    const Json& js = jss[i];
    if (!js.is_object()) rd.fail(key, "expected an object, got " + StrictReader::kind(js));
    rd.only_keys(js, key, {"name", "file", "columns"});
    Series s;
    s.name = rd.string(js, key, "name");
    if (!is_safe_file_stem(s.name))
      rd.fail(key + ".name", "'" + s.name + "' is not a file stem (letters, digits, . _ -)");
    const std::string file = rd.string(js, key, "file");
    if (file != "series/" + s.name + ".csv")
      rd.fail(key + ".file", "must be \"series/" + s.name + ".csv\"");
    const Json& cols = rd.array(js, key, "columns");
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (!cols[c].is_string())
        rd.fail(key + ".columns[" + std::to_string(c) + "]", "expected a string");
      s.columns.push_back(cols[c].get<std::string>());
    }
    r.series.push_back(std::move(s));
  }

  const Json& jpl = rd.array(j, "", "plots");
  for (std::size_t i = 0; i < jpl.size(); ++i) {
    const std::string key = "plots[" + std::to_string(i) + "]";
    const Json& jq = jpl[i];
    if (!jq.is_object()) rd.fail(key, "expected an object, got " + StrictReader::kind(jq));
    rd.only_keys(jq, key, {"name", "title", "xlabel", "ylabel", "logx", "logy", "lines"});
    Plot plot;
    plot.name = rd.string(jq, key, "name");
    plot.title = rd.string(jq, key, "title");
    plot.xlabel = rd.string(jq, key, "xlabel");
    plot.ylabel = rd.string(jq, key, "ylabel");
    plot.logx = rd.boolean(jq, key, "logx");
    plot.logy = rd.boolean(jq, key, "logy");
    const Json& lines = rd.array(jq, key, "lines");
    for (std::size_t l = 0; l < lines.size(); ++l) {
      const std::string lkey = key + ".lines[" + std::to_string(l) + "]";
      const Json& jl = lines[l];
      if (!jl.is_object()) rd.fail(lkey, "expected an object, got " + StrictReader::kind(jl));
      rd.only_keys(jl, lkey,
                   {"series", "x", "y", "title", "style", "radius", "color", "value", "error"});
      PlotLine line;
      line.series = rd.string(jl, lkey, "series");
      line.x = rd.string(jl, lkey, "x");
      line.y = rd.string(jl, lkey, "y");
      line.title = rd.string(jl, lkey, "title");
      line.style = rd.string(jl, lkey, "style");
      if (jl.contains("radius")) line.radius = rd.string(jl, lkey, "radius");
      if (jl.contains("color")) line.color = rd.string(jl, lkey, "color");
      if (jl.contains("value")) line.value = rd.string(jl, lkey, "value");
      if (jl.contains("error")) line.error = rd.string(jl, lkey, "error");
      plot.lines.push_back(std::move(line));
    }
    r.plots.push_back(std::move(plot));
  }

  if (j.contains("tables")) {
    const Json& jts = rd.array(j, "", "tables");
    for (std::size_t i = 0; i < jts.size(); ++i) {
      const std::string key = "tables[" + std::to_string(i) + "]";
      const Json& jt = jts[i];
      if (!jt.is_object()) rd.fail(key, "expected an object, got " + StrictReader::kind(jt));
      rd.only_keys(jt, key, {"name", "title", "columns", "rows", "note"});
      Table t;
      t.name = rd.string(jt, key, "name");
      t.title = rd.string(jt, key, "title");
      t.note = rd.string(jt, key, "note");
      auto strings = [&](const Json& a, const std::string& akey) {
        std::vector<std::string> out;
        for (std::size_t c = 0; c < a.size(); ++c) {
          if (!a[c].is_string()) rd.fail(akey + "[" + std::to_string(c) + "]", "expected a string");
          out.push_back(a[c].get<std::string>());
        }
        return out;
      };
      t.columns = strings(rd.array(jt, key, "columns"), key + ".columns");
      const Json& rows = rd.array(jt, key, "rows");
      for (std::size_t row = 0; row < rows.size(); ++row) {
        const std::string rkey = key + ".rows[" + std::to_string(row) + "]";
        if (!rows[row].is_array())
          rd.fail(rkey, "expected an array, got " + StrictReader::kind(rows[row]));
        t.rows.push_back(strings(rows[row], rkey));
      }
      r.tables.push_back(std::move(t));
    }
  }

  // Names, references between plots and series, columns: before touching any CSV.
  validate_case_result(r, path.string());

  for (auto& s : r.series) {
    const fs::path csv = fs::path("series") / (s.name + ".csv");
    s.rows = parse_series_csv(read_file_inside(dir, csv, max_series_csv_bytes, "the series CSV"),
                              s.columns, (dir / csv).string(), max_series_rows);
  }
  return r;
}

}  // namespace fbvv::results
