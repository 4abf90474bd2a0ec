// Key-tracking TOML reader (see toml_reader.hpp).
#include "solver/io/toml_reader.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "solver/io/did_you_mean.hpp"
#include "toml_input/hardened_toml.hpp"

namespace fbvv::io {

namespace {
/// toml11's messages start with "[error] "; the command line adds its own "error:".
std::string without_error_prefix(std::string text) {
  const std::string prefix = "[error] ";
  if (text.compare(0, prefix.size(), prefix) == 0) text.erase(0, prefix.size());
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}
}  // namespace

TomlValue parse_toml(const std::string& text, const std::string& origin) {
  return toml_input::parse_toml_text<TomlValue>(text, origin);
}

std::string describe_value(const TomlValue& v) {
  switch (v.type()) {
    case toml::value_t::boolean:
      return fmt::format("a boolean ({})", v.as_boolean() ? "true" : "false");
    case toml::value_t::integer:
      return fmt::format("an integer ({})", v.as_integer());
    case toml::value_t::floating:
      return fmt::format("a float ({:.6g})", v.as_floating());
    case toml::value_t::string:
      return toml_input::bounded_lines(fmt::format("a string (\"{}\")", v.as_string().str));
    case toml::value_t::array:
      return fmt::format("an array of {} element(s)", v.as_array().size());
    case toml::value_t::table:
      return "a table";
    case toml::value_t::empty:
      return "nothing";
    default:
      return "a date/time";
  }
}

void SourceMap::record(const std::string& key, const TomlValue* node, std::string written_key) {
  entries_[key] = Entry{node, std::move(written_key)};
}

SourceMap::Located SourceMap::locate(const std::string& key) const {
  std::string k = key;
  bool exact = true;
  while (!k.empty()) {
    auto it = entries_.find(k);
    if (it != entries_.end() && it->second.node != nullptr) return {&it->second, exact};
    exact = false;
    const auto cut = k.find_last_of(".[");
    k = cut == std::string::npos ? std::string() : k.substr(0, cut);
  }
  return {};
}

std::string input_error_message(const std::string& origin, const std::string& key,
                                const std::string& what, const std::vector<ErrorPoint>& points,
                                const std::vector<std::string>& hints) {
  const TomlValue* first = points.empty() ? nullptr : points.front().node;
  std::string head = origin;
  if (first != nullptr) head += fmt::format(":{}", first->location().line());
  head += ": ";
  if (!key.empty()) head += key + ": ";
  head += what;

  std::vector<ErrorPoint> located;
  for (const auto& p : points)
    if (p.node != nullptr) located.push_back(p);
  if (located.size() > 3) located.resize(3);
  std::string text;
  switch (located.size()) {
    case 1:
      text = toml::format_error(head, *located[0].node, located[0].caption, hints, false);
      break;
    case 2:
      text = toml::format_error(head, *located[0].node, located[0].caption, *located[1].node,
                                located[1].caption, hints, false);
      break;
    case 3:
      text = toml::format_error(head, *located[0].node, located[0].caption, *located[1].node,
                                located[1].caption, *located[2].node, located[2].caption, hints,
                                false);
      break;
    default:
      break;
  }
  if (!text.empty()) return toml_input::bounded_message(without_error_prefix(text));
  for (const auto& h : hints) head += "\nHint: " + h;
  return toml_input::bounded_message(head);
}

TableReader::TableReader(const TomlValue& table, std::string path, SourceMap& sources)
    : table_(&table), path_(std::move(path)), sources_(&sources) {}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const TomlValue* TableReader::find(std::string_view key) {
  const std::string k(key);
  if (std::find(known_.begin(), known_.end(), k) == known_.end()) known_.push_back(k);
  const auto& t = table_->as_table();
  const auto it = t.find(k);
  if (it == t.end()) return nullptr;
  sources_->record(key_path(key), &it->second);
  return &it->second;
}

[[noreturn]] void TableReader::fail_at(const TomlValue& node, const std::string& full_key,
                                       const std::string& what,
                                       const std::vector<std::string>& hints) const {
  throw InputError(
      input_error_message(sources_->origin(), full_key, what, {{&node, "here"}}, hints));
}

[[noreturn]] void TableReader::fail(std::string_view key, const std::string& what,
                                    const std::vector<std::string>& hints) const {
  const auto& t = table_->as_table();
  const auto it = t.find(std::string(key));
  const TomlValue* node = it != t.end() ? &it->second : table_node_or_null();
  throw InputError(input_error_message(sources_->origin(), key_path(key), what,
                                       {{node, it != t.end() ? "here" : "in this table"}}, hints));
}

[[noreturn]] void TableReader::missing(std::string_view key, std::string_view meaning) const {
  std::vector<std::string> hints;
  // A present-but-unknown key close to the missing one is most likely a typo of it.
  for (const auto& [k, v] : table_->as_table()) {
    if (std::find(known_.begin(), known_.end(), k) != known_.end()) continue;
    if (nearest_candidate(k, {std::string(key)}))
      hints.push_back(fmt::format("line {} has the unknown key \"{}\": did you mean \"{}\"?",
                                  v.location().line(), k, key));
  }
  const std::string where =
      path_.empty() ? "at the top level of the file" : fmt::format("in [{}]", path_);
  throw InputError(
      input_error_message(sources_->origin(), key_path(key),
                          fmt::format("required value is missing {} ({})", where, meaning),
                          {{table_node_or_null(), "this table"}}, hints));
}

double TableReader::to_number(const TomlValue& v, const std::string& full_key, Infinity inf) const {
  if (v.is_integer()) return static_cast<double>(v.as_integer());
  if (!v.is_floating()) fail_at(v, full_key, "expected a number, found " + describe_value(v));
  const double x = v.as_floating();
  if (std::isnan(x)) fail_at(v, full_key, "found nan; expected a number");
  if (std::isinf(x) && inf == Infinity::forbidden)
    fail_at(v, full_key, fmt::format("found {}; expected a finite number", x));
  return x;
}

std::optional<double> TableReader::number(std::string_view key, Infinity inf) {
  const TomlValue* v = find(key);
  if (v == nullptr) return std::nullopt;
  return to_number(*v, key_path(key), inf);
}

double TableReader::required_number(std::string_view key, std::string_view meaning, Infinity inf) {
  const auto x = number(key, inf);
  if (!x) missing(key, meaning);
  return *x;
}

std::optional<std::int64_t> TableReader::integer(std::string_view key) {
  const TomlValue* v = find(key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_integer())
    fail_at(*v, key_path(key), "expected an integer, found " + describe_value(*v));
  return v->as_integer();
}

std::optional<bool> TableReader::boolean(std::string_view key) {
  const TomlValue* v = find(key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_boolean())
    fail_at(*v, key_path(key), "expected a boolean (true or false), found " + describe_value(*v));
  return v->as_boolean();
}

std::optional<std::string> TableReader::string(std::string_view key) {
  const TomlValue* v = find(key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_string()) fail_at(*v, key_path(key), "expected a string, found " + describe_value(*v));
  return v->as_string().str;
}

std::string TableReader::required_string(std::string_view key, std::string_view meaning) {
  const auto s = string(key);
  if (!s) missing(key, meaning);
  return *s;
}

std::string TableReader::choice(std::string_view key, const std::vector<std::string>& allowed,
                                const std::string& fallback) {
  const auto s = string(key);
  if (!s) return fallback;
  if (std::find(allowed.begin(), allowed.end(), *s) != allowed.end()) return *s;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  std::vector<std::string> hints;
  if (const auto near = nearest_candidate(*s, allowed))
    hints.push_back(fmt::format("did you mean \"{}\"?", *near));
  fail_at(*find(key), key_path(key), fmt::format("found \"{}\"; allowed: {}", *s, list), hints);
}

std::optional<std::vector<double>> TableReader::number_array(std::string_view key, Infinity inf) {
  const TomlValue* v = find(key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_array())
    fail_at(*v, key_path(key), "expected an array of numbers, found " + describe_value(*v));
  std::vector<double> out;
  const auto& a = v->as_array();
  for (std::size_t i = 0; i < a.size(); ++i)
    out.push_back(to_number(a[i], fmt::format("{}[{}]", key_path(key), i), inf));
  return out;
}

std::optional<std::vector<bool>> TableReader::boolean_array(std::string_view key) {
  const TomlValue* v = find(key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_array())
    fail_at(*v, key_path(key), "expected an array of booleans, found " + describe_value(*v));
  std::vector<bool> out;
  const auto& a = v->as_array();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_boolean())
      fail_at(a[i], fmt::format("{}[{}]", key_path(key), i),
              "expected a boolean (true or false), found " + describe_value(a[i]));
    out.push_back(a[i].as_boolean());
  }
  return out;
}

std::optional<TableReader> TableReader::table(std::string_view key) {
  const TomlValue* v = find(key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_table())
    fail_at(*v, key_path(key),
            fmt::format("expected a table ([{}]), found {}", key_path(key), describe_value(*v)));
  return TableReader(*v, key_path(key), *sources_);
}

TableReader TableReader::required_table(std::string_view key, std::string_view meaning) {
  auto t = table(key);
  if (!t) missing(key, fmt::format("the [{}] table: {}", key_path(key), meaning));
  return *t;
}

std::vector<TableReader> TableReader::table_array(std::string_view key) {
  const TomlValue* v = find(key);
  std::vector<TableReader> out;
  if (v == nullptr) return out;
  const std::string what =
      fmt::format("expected an array of tables ([[{}]] entries)", key_path(key));
  if (!v->is_array()) fail_at(*v, key_path(key), what + ", found " + describe_value(*v));
  const auto& a = v->as_array();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string p = fmt::format("{}[{}]", key_path(key), i);
    if (!a[i].is_table()) fail_at(a[i], p, what + "; this element is " + describe_value(a[i]));
    sources_->record(p, &a[i]);
    out.emplace_back(a[i], p, *sources_);
  }
  return out;
}

void TableReader::forbid(std::string_view key, std::string_view reason) {
  if (const TomlValue* v = find(key))
    fail_at(*v, key_path(key), fmt::format("this key is not used here: {}", reason),
            {"remove it, or change the setting that excludes it"});
}

void TableReader::finish() const {
  std::vector<std::pair<std::uint_least32_t, std::string>> unknown;
  for (const auto& [k, v] : table_->as_table())
    if (std::find(known_.begin(), known_.end(), k) == known_.end())
      unknown.emplace_back(v.location().line(), k);
  if (unknown.empty()) return;
  std::sort(unknown.begin(), unknown.end());
  const std::string& key = unknown.front().second;
  const TomlValue& node = table_->as_table().at(key);

  std::vector<std::string> hints;
  if (const auto near = nearest_candidate(key, known_))
    hints.push_back(fmt::format("did you mean \"{}\"?", *near));
  std::string allowed;
  for (const auto& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
  hints.push_back(fmt::format("keys allowed {}: {}",
                              path_.empty() ? "at the top level" : "in [" + path_ + "]", allowed));
  if (unknown.size() > 1) {
    std::string others;
    for (std::size_t i = 1; i < unknown.size(); ++i)
      others +=
          fmt::format("{}\"{}\" (line {})", i > 1 ? ", " : "", unknown[i].second, unknown[i].first);
    hints.push_back("also unknown here: " + others);
  }
  const std::string what = node.is_table() ? "unknown table" : "unknown key";
  throw InputError(input_error_message(sources_->origin(), key_path(key), what,
                                       {{&node, "not a key of this table"}}, hints));
}

}  // namespace fbvv::io
