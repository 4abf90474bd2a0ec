// A small key-tracking reader over toml11 (v3) for case files: typed getters that
// accept an integer where a number is wanted, reject NaN (and infinity unless
// asked for), remember which keys were asked for, and report every key nobody
// asked for as unknown, with a "did you mean" suggestion. Every error is an
// fbvv::InputError whose first line is "<file>:<line>: <dotted.key>: <what>",
// followed by toml11's excerpt of the offending line (toml::format_error).
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <toml.hpp>
#include <vector>

namespace fbvv::io {

/// Parsed TOML with ordered tables (deterministic iteration, hence messages).
using TomlValue = toml::basic_value<toml::discard_comments, std::map, std::vector>;

/// Parses TOML text; `origin` names it in messages. Syntax errors become InputError
/// naming origin:line, with toml11's explanation.
TomlValue parse_toml(const std::string& text, const std::string& origin);

/// "a float (2.5)", "a string (\"abc\")", "a table", ...: what a value is, for messages.
std::string describe_value(const TomlValue& v);

/// Where each key of a parsed document came from, by full dotted key
/// ("contact.restitution", "particles.list[3].radius"), so that checks made after
/// loading (validate_case) can still point at the file line.
class SourceMap {
 public:
  struct Entry {
    const TomlValue* node = nullptr;  ///< the value in the document
    std::string written_key;          ///< the key as written, if it differs (alias)
  };
  struct Located {
    const Entry* entry = nullptr;  ///< nullptr: neither the key nor an ancestor is in the file
    bool exact = false;            ///< false: `entry` is the nearest ancestor table
  };

  explicit SourceMap(std::string origin) : origin_(std::move(origin)) {}
  const std::string& origin() const { return origin_; }
  void record(const std::string& key, const TomlValue* node, std::string written_key = {});
  Located locate(const std::string& key) const;

 private:
  std::string origin_;
  std::map<std::string, Entry> entries_;
};

/// One place in the document an error points at, with the caption under it.
struct ErrorPoint {
  const TomlValue* node = nullptr;
  std::string caption;
};

/// The text of an InputError: "<origin>:<line>: <key>: <what>" (":<line>" only when
/// the first point has a node), then toml11's excerpt for up to three points, then
/// "Hint: ..." lines.
std::string input_error_message(const std::string& origin, const std::string& key,
                                const std::string& what, const std::vector<ErrorPoint>& points,
                                const std::vector<std::string>& hints = {});

enum class Infinity { forbidden, allowed };

/// Reads one TOML table. Copyable; holds pointers into the document, which must
/// outlive it. Call finish() once every key has been read.
class TableReader {
 public:
  /// `path` is the table's dotted key ("" for the document root).
  TableReader(const TomlValue& table, std::string path, SourceMap& sources);

  const std::string& path() const { return path_; }
  const TomlValue& node() const { return *table_; }
  SourceMap& sources() const { return *sources_; }
  /// Full dotted key of a key of this table.
  std::string key_path(std::string_view key) const;

  /// The value at `key` or nullptr; registers the key as known and records it.
  const TomlValue* find(std::string_view key);

  std::optional<double> number(std::string_view key, Infinity inf = Infinity::forbidden);
  double required_number(std::string_view key, std::string_view meaning,
                         Infinity inf = Infinity::forbidden);
  std::optional<std::int64_t> integer(std::string_view key);
  std::optional<bool> boolean(std::string_view key);
  std::optional<std::string> string(std::string_view key);
  std::string required_string(std::string_view key, std::string_view meaning);
  /// A string that must be one of `allowed`; `fallback` when absent.
  std::string choice(std::string_view key, const std::vector<std::string>& allowed,
                     const std::string& fallback);
  std::optional<std::vector<double>> number_array(std::string_view key,
                                                  Infinity inf = Infinity::forbidden);
  std::optional<std::vector<bool>> boolean_array(std::string_view key);

  std::optional<TableReader> table(std::string_view key);
  TableReader required_table(std::string_view key, std::string_view meaning);
  /// [[key]] entries (or an inline array of tables); empty when absent.
  std::vector<TableReader> table_array(std::string_view key);

  /// A key that is valid in this table but not with the current settings: an error
  /// saying `reason` if present.
  void forbid(std::string_view key, std::string_view reason);

  /// Throws for the first key (by line) that was never asked for.
  void finish() const;

  [[noreturn]] void missing(std::string_view key, std::string_view meaning) const;
  /// An error at `key` (its value if present, else this table).
  [[noreturn]] void fail(std::string_view key, const std::string& what,
                         const std::vector<std::string>& hints = {}) const;
  [[noreturn]] void fail_at(const TomlValue& node, const std::string& full_key,
                            const std::string& what,
                            const std::vector<std::string>& hints = {}) const;

  /// Conversions for values the caller found itself (array elements).
  double to_number(const TomlValue& v, const std::string& full_key, Infinity inf) const;

 private:
  const TomlValue* table_node_or_null() const { return path_.empty() ? nullptr : table_; }
  const TomlValue* table_;
  std::string path_;
  SourceMap* sources_;
  std::vector<std::string> known_;
};

}  // namespace fbvv::io
