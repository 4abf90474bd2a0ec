// The gate's acceptance file (see acceptance.hpp).
#include "reports/acceptance.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <toml.hpp>

#include "common/error.hpp"
#include "results/bounded_file_read.hpp"
#include "toml_input/hardened_toml.hpp"

namespace fbvv::report {
namespace {

using Value = toml::value;

[[noreturn]] void fail_at(const std::string& message, const Value& v, const std::string& here) {
  // The quoted line of the file is cut: a megabyte-long line must not echo whole.
  throw InputError(toml_input::bounded_message(toml::format_error(message, v, here)));
}

void only_keys(const Value& table, const std::string& where,
               std::initializer_list<const char*> allowed) {
  for (const auto& [key, v] : table.as_table()) {
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      fail_at("unknown key '" + key + "' in " + where + " (allowed: " + list + ")", v,
              "unknown key");
    }
  }
}

double tolerance(const Value& table, const std::string& key, const std::string& where) {
  const Value& v = table.at(key);
  double x = 0.0;
  if (v.is_floating())
    x = v.as_floating();
  else if (v.is_integer())
    x = static_cast<double>(v.as_integer());
  else
    fail_at("key '" + key + "' in " + where + " must be a number", v, "not a number");
  if (!std::isfinite(x) || x < 0.0)
    fail_at("key '" + key + "' in " + where + " must be a finite number >= 0", v, "here");
  return x;
}

}  // namespace

std::string to_string(EnsembleTest t) {
  switch (t) {
    case EnsembleTest::exact:
      return "exact";
    case EnsembleTest::equivalence:
      return "equivalence";
    case EnsembleTest::difference:
      return "difference";
  }
  return "exact";
}

double ResolvedTolerance::allowed(double baseline) const {
  return std::max(tol_abs, tol_rel * std::abs(baseline));
}

bool glob_match(const std::string& pattern, const std::string& key) {
  return ::fnmatch(pattern.c_str(), key.c_str(), 0) == 0;
}

ResolvedTolerance Acceptance::resolve(const std::string& key) const {
  ResolvedTolerance r;
  r.tol_abs = tol_abs;
  r.tol_rel = tol_rel;
  r.source = "defaults";
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const auto& rule = rules[i];
    if (!glob_match(rule.pattern, key)) continue;
    if (rule.tol_abs) r.tol_abs = *rule.tol_abs;
    if (rule.tol_rel) r.tol_rel = *rule.tol_rel;
    r.ignore = rule.ignore;
    r.known_disagreement = rule.known_disagreement;
    r.test = rule.test;
    r.note = rule.note;
    r.source = "rule " + std::to_string(i + 1) + " (" + rule.pattern + ")";
    break;
  }
  return r;
}

Acceptance parse_acceptance(const std::string& text, const std::string& name) {
  const Value root = toml_input::parse_toml_text<Value>(text, name);
  Acceptance a;
  try {
    only_keys(root, "the acceptance file", {"defaults", "rule"});
    if (root.contains("defaults")) {
      const Value& d = root.at("defaults");
      if (!d.is_table()) fail_at("'defaults' must be a table: [defaults]", d, "here");
      only_keys(d, "[defaults]", {"tol_abs", "tol_rel"});
      if (d.contains("tol_abs")) a.tol_abs = tolerance(d, "tol_abs", "[defaults]");
      if (d.contains("tol_rel")) a.tol_rel = tolerance(d, "tol_rel", "[defaults]");
    }
    if (root.contains("rule")) {
      const Value& rules = root.at("rule");
      if (!rules.is_array()) fail_at("'rule' must be an array of tables: [[rule]]", rules, "here");
      for (std::size_t i = 0; i < rules.as_array().size(); ++i) {
        const Value& r = rules.as_array()[i];
        const std::string where = "[[rule]] number " + std::to_string(i + 1);
        if (!r.is_table()) fail_at(where + " must be a table", r, "here");
        only_keys(
            r, where,
            {"pattern", "tol_abs", "tol_rel", "ignore", "known_disagreement", "note", "test"});
        AcceptanceRule rule;
        if (!r.contains("pattern")) fail_at(where + " needs a key 'pattern'", r, "this rule");
        const Value& p = r.at("pattern");
        if (!p.is_string() || p.as_string().str.empty())
          fail_at("key 'pattern' in " + where + " must be a non-empty string", p, "here");
        rule.pattern = p.as_string().str;
        if (r.contains("tol_abs")) rule.tol_abs = tolerance(r, "tol_abs", where);
        if (r.contains("tol_rel")) rule.tol_rel = tolerance(r, "tol_rel", where);
        if (r.contains("ignore")) {
          const Value& ig = r.at("ignore");
          if (!ig.is_boolean())
            fail_at("key 'ignore' in " + where + " must be true or false", ig, "here");
          rule.ignore = ig.as_boolean();
        }
        if (r.contains("note")) {
          const Value& n = r.at("note");
          if (!n.is_string()) fail_at("key 'note' in " + where + " must be a string", n, "here");
          rule.note = n.as_string().str;
        }
        if (r.contains("known_disagreement")) {
          const Value& k = r.at("known_disagreement");
          if (!k.is_boolean())
            fail_at("key 'known_disagreement' in " + where + " must be true or false", k, "here");
          rule.known_disagreement = k.as_boolean();
          if (rule.known_disagreement && rule.note.empty())
            fail_at(
                where + ": known_disagreement = true needs a 'note' saying what disagrees and why",
                r, "this rule");
        }
        if (r.contains("test")) {
          const Value& t = r.at("test");
          const std::string allowed = "allowed: \"exact\", \"equivalence\", \"difference\"";
          if (!t.is_string())
            fail_at("key 'test' in " + where + " must be a string (" + allowed + ")", t, "here");
          const std::string& name = t.as_string().str;
          if (name == "exact")
            rule.test = EnsembleTest::exact;
          else if (name == "equivalence")
            rule.test = EnsembleTest::equivalence;
          else if (name == "difference")
            rule.test = EnsembleTest::difference;
          else
            fail_at("key 'test' in " + where + ": unknown test '" + name + "' (" + allowed + ")", t,
                    "here");
          if (rule.test != EnsembleTest::exact && !rule.tol_abs && !rule.tol_rel)
            fail_at(where + ": test = \"" + name +
                        "\" needs tol_abs or tol_rel in the same rule (the equivalence margin)",
                    r, "this rule");
          if (rule.test != EnsembleTest::exact && rule.ignore)
            fail_at(where + ": test = \"" + name + "\" and ignore = true contradict each other", r,
                    "this rule");
        }
        if (!rule.ignore && !rule.known_disagreement && !rule.tol_abs && !rule.tol_rel &&
            !r.contains("test"))
          fail_at(where +
                      " sets nothing: give tol_abs, tol_rel, test, ignore = true or "
                      "known_disagreement = true",
                  r, "this rule");
        a.rules.push_back(std::move(rule));
      }
    }
  } catch (const toml::exception& e) {
    throw InputError(std::string(e.what()));
  }
  return a;
}

Acceptance read_acceptance(const std::filesystem::path& file) {
  return parse_acceptance(
      results::read_regular_file(file, results::max_acceptance_bytes, "the acceptance file"),
      file.string());
}

}  // namespace fbvv::report
