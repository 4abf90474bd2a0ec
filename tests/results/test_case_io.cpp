// write_case_result / read_case_result: exact round trip of every field, non-finite
// numbers, and strict reading (errors name the file and the key).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "results/results.hpp"
#include "results/validate.hpp"
#include "sample_result.hpp"

namespace fbvv::results {
namespace {

using testing::sample_result;
using testing::ScratchDir;
using testing::slurp;
using testing::spit;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

bool same_bits(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(CaseIo, RoundTripIsExact) {
  ScratchDir tmp;
  const CaseResult w = sample_result();
  write_case_result(w, tmp.path() / "case");
  const CaseResult r = read_case_result(tmp.path() / "case");

  EXPECT_EQ(r.suite, w.suite);
  EXPECT_EQ(r.case_id, w.case_id);
  EXPECT_EQ(r.title, w.title);
  EXPECT_EQ(r.description, w.description);
  EXPECT_EQ(r.provenance.git_commit, w.provenance.git_commit);
  EXPECT_EQ(r.provenance.compiler, w.provenance.compiler);
  EXPECT_EQ(r.provenance.cxx_flags, w.provenance.cxx_flags);
  EXPECT_EQ(r.provenance.build_type, w.provenance.build_type);
  EXPECT_EQ(r.provenance.fbvv_version, w.provenance.fbvv_version);
  EXPECT_EQ(r.provenance.date_utc, w.provenance.date_utc);
  EXPECT_EQ(r.provenance.host, w.provenance.host);
  EXPECT_EQ(r.provenance.case_sha256, w.provenance.case_sha256);
  EXPECT_EQ(r.provenance.threads, w.provenance.threads);
  EXPECT_TRUE(same_bits(r.wall_time_s, w.wall_time_s));

  ASSERT_EQ(r.metrics.size(), w.metrics.size());
  for (std::size_t i = 0; i < w.metrics.size(); ++i) {
    const auto& a = w.metrics[i];
    const auto& b = r.metrics[i];
    EXPECT_EQ(b.name, a.name);
    EXPECT_TRUE(same_bits(b.value, a.value)) << a.name;
    EXPECT_EQ(b.unit, a.unit);
    ASSERT_EQ(b.reference.has_value(), a.reference.has_value());
    if (a.reference) {
      EXPECT_TRUE(same_bits(*b.reference, *a.reference));
    }
    EXPECT_TRUE(same_bits(b.tol_abs, a.tol_abs));
    EXPECT_TRUE(same_bits(b.tol_rel, a.tol_rel));
    EXPECT_EQ(b.comparison, a.comparison);
    EXPECT_EQ(b.description, a.description);
    EXPECT_EQ(b.verdict(), a.verdict());
  }

  ASSERT_EQ(r.series.size(), 1u);
  EXPECT_EQ(r.series[0].name, w.series[0].name);
  EXPECT_EQ(r.series[0].columns, w.series[0].columns);
  ASSERT_EQ(r.series[0].rows.size(), w.series[0].rows.size());
  for (std::size_t i = 0; i < w.series[0].rows.size(); ++i)
    for (std::size_t c = 0; c < w.series[0].columns.size(); ++c)
      EXPECT_TRUE(same_bits(r.series[0].rows[i][c], w.series[0].rows[i][c])) << i << "," << c;

  ASSERT_EQ(r.plots.size(), 2u);
  EXPECT_EQ(r.plots[1].lines[0].style, "circles");
  EXPECT_EQ(r.plots[1].lines[0].radius, "v [m/s]");
  EXPECT_EQ(r.plots[1].lines[0].color, "x [m]");
  EXPECT_TRUE(r.plots[0].lines[0].radius.empty());
  const auto& p = r.plots[0];
  EXPECT_EQ(p.name, "position");
  EXPECT_EQ(p.title, "Position over time");
  EXPECT_EQ(p.xlabel, "t [s]");
  EXPECT_EQ(p.ylabel, "x [m]");
  EXPECT_FALSE(p.logx);
  EXPECT_TRUE(p.logy);
  ASSERT_EQ(p.lines.size(), 2u);
  EXPECT_EQ(p.lines[1].series, "trajectory");
  EXPECT_EQ(p.lines[1].x, "t [s]");
  EXPECT_EQ(p.lines[1].y, "v [m/s]");
  EXPECT_EQ(p.lines[1].title, "velocity");
  EXPECT_EQ(p.lines[1].style, "points");
}

TEST(CaseIo, FileLayoutFollowsTheSchema) {
  ScratchDir tmp;
  write_case_result(sample_result(), tmp.path() / "case");
  const Json j = Json::parse(slurp(tmp.path() / "case" / "metrics.json"));
  EXPECT_EQ(j.at("schema"), "fbvv-results/1");
  EXPECT_EQ(j.at("case"), "sample-case");
  EXPECT_TRUE(j.at("metrics")[2].at("reference").is_null());  // the info metric
  EXPECT_EQ(j.at("metrics")[0].at("verdict"), "pass");
  EXPECT_EQ(j.at("metrics")[2].at("verdict"), "info");
  EXPECT_EQ(j.at("series")[0].at("file"), "series/trajectory.csv");
  const std::string csv = slurp(tmp.path() / "case" / "series" / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t [s],x [m],v [m/s]");
  EXPECT_NE(csv.find("0.001,nan,inf\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("0.33333333333333331"), std::string::npos) << csv;  // %.17g
}

TEST(CaseIo, NanMetricIsWrittenAsStringAndFailsAfterReading) {
  ScratchDir tmp;
  CaseResult w = sample_result();
  w.metrics[0].value = std::nan("");
  w.metrics[1].value = -HUGE_VAL;  // an upper bound that -inf would "satisfy"
  write_case_result(w, tmp.path() / "case");
  const Json j = Json::parse(slurp(tmp.path() / "case" / "metrics.json"));
  EXPECT_EQ(j.at("metrics")[0].at("value"), "nan");
  EXPECT_EQ(j.at("metrics")[0].at("verdict"), "fail");
  EXPECT_EQ(j.at("metrics")[1].at("value"), "-inf");
  EXPECT_EQ(j.at("metrics")[1].at("verdict"), "fail");
  const CaseResult r = read_case_result(tmp.path() / "case");
  EXPECT_TRUE(std::isnan(r.metrics[0].value));
  EXPECT_EQ(r.metrics[0].verdict(), Verdict::fail);
  EXPECT_EQ(r.metrics[1].value, -HUGE_VAL);
  EXPECT_EQ(r.metrics[1].verdict(), Verdict::fail);
  EXPECT_EQ(r.verdict(), Verdict::fail);
}

/// Writes a valid case, applies `edit` to its metrics.json, and returns the message
/// of the InputError that reading it must throw.
template <class Edit>
std::string read_error_after(Edit edit) {
  ScratchDir tmp;
  const fs::path dir = tmp.path() / "case";
  write_case_result(sample_result(), dir);
  Json j = Json::parse(slurp(dir / "metrics.json"));
  edit(j);
  spit(dir / "metrics.json", j.dump(2));
  try {
    read_case_result(dir);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find((dir / "metrics.json").string()), std::string::npos) << msg;
    return msg;
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

TEST(CaseIo, MissingKeysAreNamed) {
  EXPECT_NE(read_error_after([](Json& j) { j.erase("suite"); }).find("key 'suite': missing"),
            std::string::npos);
  EXPECT_NE(read_error_after([](Json& j) {
              j["metrics"][1].erase("tol_rel");
            }).find("key 'metrics[1].tol_rel': missing"),
            std::string::npos);
  EXPECT_NE(read_error_after([](Json& j) {
              j["provenance"].erase("host");
            }).find("key 'provenance.host': missing"),
            std::string::npos);
  EXPECT_NE(read_error_after([](Json& j) {
              j["plots"][0]["lines"][1].erase("style");
            }).find("key 'plots[0].lines[1].style': missing"),
            std::string::npos);
}

TEST(CaseIo, WrongTypesUnknownKeysAndValuesAreNamed) {
  EXPECT_NE(read_error_after([](Json& j) {
              j["metrics"][0]["value"] = "0.5";
            }).find("key 'metrics[0].value': expected a number"),
            std::string::npos);
  EXPECT_NE(read_error_after([](Json& j) {
              j["metrics"][0]["value"] = nullptr;
            }).find("key 'metrics[0].value'"),
            std::string::npos);
  EXPECT_NE(read_error_after([](Json& j) {
              j["metrics"][0]["comparison"] = "around";
            }).find("key 'metrics[0].comparison': unknown comparison 'around'"),
            std::string::npos);
  EXPECT_NE(read_error_after([](Json& j) {
              j["metrics"][0]["tolerance"] = 1;
            }).find("key 'metrics[0].tolerance': unknown key"),
            std::string::npos);
  EXPECT_NE(read_error_after([](Json& j) {
              j["plots"][0]["logx"] = 1;
            }).find("key 'plots[0].logx': expected true or false"),
            std::string::npos);
  EXPECT_NE(read_error_after([](Json& j) { j["schema"] = "fbvv-results/2"; }).find("key 'schema'"),
            std::string::npos);
  EXPECT_NE(read_error_after([](Json& j) {
              j["provenance"]["threads"] = 0;
            }).find("key 'provenance.threads'"),
            std::string::npos);
}

TEST(CaseIo, AVerdictThatContradictsTheRulesIsRejected) {
  // A NaN claiming to pass is never believed.
  const std::string msg = read_error_after([](Json& j) {
    j["metrics"][0]["value"] = "nan";
    j["metrics"][0]["verdict"] = "pass";
  });
  EXPECT_NE(msg.find("key 'metrics[0].verdict'"), std::string::npos) << msg;
  EXPECT_NE(read_error_after([](Json& j) {
              j["metrics"][0]["verdict"] = "ok";
            }).find("unknown verdict 'ok'"),
            std::string::npos);
}

TEST(CaseIo, InconsistentReferencesAreNamed) {
  EXPECT_NE(read_error_after([](Json& j) {
              j["plots"][0]["lines"][0]["series"] = "nope";
            }).find("key 'plots[0].lines[0].series': unknown series 'nope'"),
            std::string::npos);
  EXPECT_NE(read_error_after([](Json& j) {
              j["plots"][0]["lines"][0]["y"] = "z [m]";
            }).find("key 'plots[0].lines[0].y'"),
            std::string::npos);
  EXPECT_NE(read_error_after([](Json& j) {
              j["metrics"][1]["name"] = "restitution";
            }).find("duplicate metric name"),
            std::string::npos);
  // A series name must never lead the reader outside the case folder.
  const std::string escape = read_error_after([](Json& j) {
    j["series"][0]["name"] = "../../../etc/passwd";
    j["series"][0]["file"] = "series/../../../etc/passwd.csv";
  });
  EXPECT_NE(escape.find("key 'series[0].name'"), std::string::npos) << escape;
  EXPECT_NE(read_error_after([](Json& j) {
              j["series"][0]["file"] = "other.csv";
            }).find("key 'series[0].file'"),
            std::string::npos);
}

TEST(CaseIo, MalformedJsonAndMissingFileAreInputErrors) {
  ScratchDir tmp;
  const fs::path dir = tmp.path() / "case";
  EXPECT_THROW(read_case_result(dir), InputError);
  write_case_result(sample_result(), dir);
  spit(dir / "metrics.json", "{\"schema\": \"fbvv-results/1\", ");
  try {
    read_case_result(dir);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("metrics.json: not valid JSON"), std::string::npos)
        << e.what();
  }
  spit(dir / "metrics.json", "[1, 2]");
  EXPECT_THROW(read_case_result(dir), InputError);
}

TEST(CaseIo, MalformedSeriesCsvIsNamedWithLineAndColumn) {
  ScratchDir tmp;
  const fs::path dir = tmp.path() / "case";
  write_case_result(sample_result(), dir);
  const fs::path csv = dir / "series" / "trajectory.csv";
  auto error_for = [&](const std::string& text) {
    spit(csv, text);
    try {
      read_case_result(dir);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_for("t [s],x [m]\n1,2\n").find("header does not match"), std::string::npos);
  EXPECT_NE(error_for("t [s],x [m],v [m/s]\n1,2\n").find("line 2: 2 fields, expected 3"),
            std::string::npos);
  EXPECT_NE(error_for("t [s],x [m],v [m/s]\n1,2,3\n4,five,6\n")
                .find("line 3 column 'x [m]': not a number: 'five'"),
            std::string::npos);
  EXPECT_NE(error_for("t [s],x [m],v [m/s]\n1, 2,3\n").find("not a number"), std::string::npos);
  EXPECT_NE(error_for("t [s],x [m],v [m/s]\n1,,3\n").find("not a number"), std::string::npos);
  EXPECT_NE(error_for("").find("empty file"), std::string::npos);
  fs::remove(csv);
  EXPECT_THROW(read_case_result(dir), InputError);
  // A valid file with CRLF line ends and no final newline is accepted.
  EXPECT_EQ(error_for("t [s],x [m],v [m/s]\r\n1,2,3\r\n4,5,-inf"), "no error");
}

TEST(CaseIo, WriterRejectsInvalidResultsAndWritesNothing) {
  ScratchDir tmp;
  auto rejected = [&](auto mutate) {
    CaseResult r = sample_result();
    mutate(r);
    const fs::path dir = tmp.path() / "bad";
    EXPECT_THROW(write_case_result(r, dir), InputError);
    EXPECT_FALSE(fs::exists(dir));
    EXPECT_TRUE(fs::is_empty(tmp.path()));  // no staging folder left either
  };
  rejected([](CaseResult& r) { r.series[0].name = "../escape"; });
  rejected([](CaseResult& r) { r.series[0].columns[1] = "x,y"; });
  rejected([](CaseResult& r) { r.series[0].rows[1].pop_back(); });
  rejected([](CaseResult& r) { r.metrics[1].name = "restitution"; });
  rejected([](CaseResult& r) { r.metrics[0].name = "a/b"; });
  rejected([](CaseResult& r) { r.case_id = ""; });
  rejected([](CaseResult& r) { r.suite = "validation//x"; });
  rejected([](CaseResult& r) { r.plots[0].lines[0].style = "bars"; });
  rejected([](CaseResult& r) { r.plots[0].lines.clear(); });
  rejected([](CaseResult& r) { r.plots[1].lines[0].radius = "no such column"; });
  rejected([](CaseResult& r) { r.plots[1].lines[0].color.clear(); });
  rejected([](CaseResult& r) { r.plots[0].lines[0].radius = "x [m]"; });  // not circles
  rejected([](CaseResult& r) { r.title = "\xff\xfe not UTF-8"; });
  // A heat map needs its value column; other styles may not have one.
  rejected([](CaseResult& r) {
    r.plots[0].lines[0].style = "map";
    r.plots[0].lines[0].value = "no such column";
  });
  rejected([](CaseResult& r) { r.plots[0].lines[0].style = "map"; });      // no value column
  rejected([](CaseResult& r) { r.plots[0].lines[0].value = "v [m/s]"; });  // not a map
}

TEST(CaseIo, MapPlotRoundTripsWithItsValueColumn) {
  ScratchDir tmp;
  CaseResult w = sample_result();
  w.plots.push_back({"field",
                     "A field",
                     "x [m]",
                     "t [s]",
                     false,
                     false,
                     {{"trajectory", "x [m]", "t [s]", "map", "map", "", "", "v [m/s]"}}});
  write_case_result(w, tmp.path() / "case");
  const CaseResult r = read_case_result(tmp.path() / "case");
  ASSERT_EQ(r.plots.size(), w.plots.size());
  EXPECT_EQ(r.plots.back().lines[0].style, "map");
  EXPECT_EQ(r.plots.back().lines[0].value, "v [m/s]");
  EXPECT_EQ(r.plots[0].lines[0].value, "");  // absent for the other styles
  // A metrics.json naming a value column the series lacks is refused on reading.
  const fs::path json = tmp.path() / "case" / "metrics.json";
  std::string text = slurp(json);
  const std::string from = "\"value\": \"v [m/s]\"";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, from.size(), "\"value\": \"w [m/s]\"");
  spit(json, text);
  try {
    read_case_result(tmp.path() / "case");
    FAIL() << "accepted a map without its value column";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(".value"), std::string::npos) << e.what();
  }
}

TEST(CaseIo, TablesRoundTripAndAreOptional) {
  ScratchDir tmp;
  CaseResult w = sample_result();
  w.tables.push_back({"table7",
                      "Table 7 <as simulated>",
                      {"h0 [cm]", "u_ms [m/s]"},
                      {{"1.2", "0.43 (exp. 0.37, +16 %)"}, {"4.8", "—"}},
                      "a note, with | pipes"});
  write_case_result(w, tmp.path() / "case");
  const CaseResult r = read_case_result(tmp.path() / "case");
  ASSERT_EQ(r.tables.size(), 1u);
  EXPECT_EQ(r.tables[0].name, "table7");
  EXPECT_EQ(r.tables[0].title, w.tables[0].title);
  EXPECT_EQ(r.tables[0].columns, w.tables[0].columns);
  EXPECT_EQ(r.tables[0].rows, w.tables[0].rows);
  EXPECT_EQ(r.tables[0].note, w.tables[0].note);
  // A result without tables writes no "tables" key (files of older builds stay identical).
  write_case_result(sample_result(), tmp.path() / "plain");
  EXPECT_EQ(slurp(tmp.path() / "plain" / "metrics.json").find("\"tables\""), std::string::npos);
  EXPECT_TRUE(read_case_result(tmp.path() / "plain").tables.empty());
}

TEST(CaseIo, MalformedTablesAreNamed) {
  ScratchDir tmp;
  auto refused = [&](CaseResult w, const std::string& key) {
    try {
      write_case_result(w, tmp.path() / "bad");
      ADD_FAILURE() << "wrote a result with a bad table (" << key << ")";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(tmp.path() / "bad"));
  };
  CaseResult w = sample_result();
  w.tables.push_back({"t", "T", {"a", "b"}, {{"1", "2"}, {"3"}}, ""});
  refused(w, "tables[0].rows[1]");
  w.tables[0] = {"t", "T", {}, {}, ""};
  refused(w, "tables[0].columns");
  w.tables[0] = {"t", "T", {"a"}, {}, ""};
  w.tables.push_back(w.tables[0]);
  refused(w, "tables[1].name");
  w.tables.pop_back();
  w.tables[0].rows.assign(max_table_rows + 1, {"x"});
  refused(w, "tables[0].rows");
  // On reading: a cell that is not a string.
  w.tables[0] = {"t", "T", {"a"}, {{"cell-x"}}, ""};
  write_case_result(w, tmp.path() / "case");
  const fs::path json = tmp.path() / "case" / "metrics.json";
  std::string text = slurp(json);
  const auto at = text.find("\"cell-x\"");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 8, "1.5");
  spit(json, text);
  try {
    read_case_result(tmp.path() / "case");
    FAIL() << "accepted a numeric table cell";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tables[0].rows[0][0]"), std::string::npos) << e.what();
  }
}

TEST(CaseIo, FindCaseDirsFindsNestedCasesSorted) {
  ScratchDir tmp;
  CaseResult r = sample_result();
  write_case_result(r, tmp.path() / "verification" / "b");
  write_case_result(r, tmp.path() / "verification" / "a");
  write_case_result(r, tmp.path() / "validation" / "kuwagi2000" / "case1");
  fs::create_directories(tmp.path() / "empty" / "folder");
  const auto dirs = find_case_dirs(tmp.path());
  ASSERT_EQ(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], tmp.path() / "validation" / "kuwagi2000" / "case1");
  EXPECT_EQ(dirs[1], tmp.path() / "verification" / "a");
  EXPECT_EQ(dirs[2], tmp.path() / "verification" / "b");
  EXPECT_EQ(find_case_dirs(tmp.path() / "verification" / "a").size(), 1u);
  EXPECT_THROW(find_case_dirs(tmp.path() / "missing"), InputError);
}

}  // namespace
}  // namespace fbvv::results
