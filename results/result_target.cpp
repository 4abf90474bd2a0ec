// Checks of result targets (result_target.hpp): never replace what fbvv did not write.
#include "results/result_target.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "results/atomic_dir.hpp"
#include "results/results.hpp"

namespace fbvv::results {
namespace fs = std::filesystem;

namespace {

/// metrics.json of a previous result is small; a larger file is not one.
constexpr std::uintmax_t max_metrics_bytes = 64u << 20;

/// "dir/" -> "dir", "a/./b" -> "a/b".
fs::path normalized(const fs::path& p) {
  fs::path t = p.lexically_normal();
  if (!t.has_filename() && t.has_relative_path()) t = t.parent_path();
  return t;
}

std::string kind_of(fs::file_type t) {
  switch (t) {
    case fs::file_type::regular:
      return "a regular file";
    case fs::file_type::symlink:
      return "a symbolic link";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    case fs::file_type::block:
    case fs::file_type::character:
      return "a device";
    default:
      return "not a folder";
  }
}

/// Up to three entry names of a folder, quoted, for a message.
std::string some_entries(const fs::path& dir) {
  std::error_code ec;
  std::string out;
  int total = 0;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (++total <= 3) out += (total > 1 ? ", '" : "'") + it->path().filename().string() + "'";
  }
  if (total > 3) out += fmt::format(" and {} more", total - 3);
  return out;
}

/// True if `inner` is `outer` or lies below it (both made absolute, symlinks resolved
/// where they exist).
bool contains(const fs::path& outer, const fs::path& inner) {
  std::error_code ec;
  const fs::path o = fs::weakly_canonical(fs::absolute(outer, ec), ec);
  const fs::path i = fs::weakly_canonical(fs::absolute(inner, ec), ec);
  if (ec) return false;
  auto oi = o.begin(), ii = i.begin();
  for (; oi != o.end(); ++oi, ++ii) {
    if (oi->empty()) continue;  // a trailing separator
    if (ii == i.end() || *oi != *ii) return false;
  }
  return true;
}

/// suite and case of <dir>/metrics.json, or the reason it is not a readable result.
std::optional<std::string> read_identity(const fs::path& file, std::string& suite,
                                         std::string& case_id) {
  std::error_code ec;
  const auto st = fs::symlink_status(file, ec);
  if (st.type() != fs::file_type::regular) return "its metrics.json is " + kind_of(st.type());
  if (fs::file_size(file, ec) > max_metrics_bytes) return "its metrics.json is too large";
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const auto j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return "its metrics.json is not valid JSON";
  const auto str = [&](const char* key) -> std::optional<std::string> {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_string()) return std::nullopt;
    return it->get<std::string>();
  };
  const auto schema = str("schema"), s = str("suite"), c = str("case");
  if (schema != std::string(schema_version) || !s || !c)
    return std::string("its metrics.json is not an fbvv result (") + schema_version + ")";
  suite = *s;
  case_id = *c;
  return std::nullopt;
}

}  // namespace

std::optional<std::string> why_not_replaceable(const fs::path& dir, const std::string& suite,
                                               const std::string& case_id) {
  const fs::path t = normalized(dir);
  const std::string name = t.filename().string();
  std::error_code ec;
  if (name.empty() || name == "." || name == ".." || contains(t, fs::current_path(ec)))
    return "it is the current folder or contains it; name the result folder itself, e.g. '" +
           (fs::path("out") / (case_id.empty() ? "result" : case_id)).string() + "'";
  const auto st = fs::symlink_status(t, ec);
  if (st.type() == fs::file_type::not_found) return std::nullopt;
  if (st.type() != fs::file_type::directory)
    return "it is " + kind_of(st.type()) +
           ", not a result folder; fbvv never replaces what it did not write";
  if (fs::is_empty(t, ec) && !ec) return std::nullopt;
  const std::string allowed =
      "; give a new or empty folder, or the folder of a previous result of this case";
  if (suite.empty() || case_id.empty()) return "it is not empty (holds " + some_entries(t) + ")";
  const fs::path metrics = t / "metrics.json";
  if (fs::symlink_status(metrics, ec).type() == fs::file_type::not_found)
    return "it is not empty and is not an fbvv result (no metrics.json; it holds " +
           some_entries(t) + ")" + allowed;
  std::string found_suite, found_case;
  if (auto why = read_identity(metrics, found_suite, found_case)) return *why + allowed;
  if (found_suite != suite || found_case != case_id)
    return fmt::format(
        "it holds the result of case '{}' of suite '{}', not of case '{}' of "
        "suite '{}'{}",
        found_case, found_suite, case_id, suite, allowed);
  return std::nullopt;
}

namespace {

/// check_creatable_folder with the message prefix given whole ("<what> '<path>'").
void check_creatable(const fs::path& dir, const std::string& prefix) {
  fs::path p = normalized(dir.empty() ? fs::path(".") : dir);
  std::error_code ec;
  // The nearest part of the path that exists must be a folder we may write into.
  while (true) {
    const auto st = fs::status(p, ec);  // parts may be symbolic links to folders
    if (st.type() == fs::file_type::directory) break;
    if (st.type() != fs::file_type::not_found)
      throw InputError(fmt::format("{}: '{}' is {}, so no folder can be created there", prefix,
                                   p.string(), kind_of(st.type())));
    if (!p.has_relative_path() || !p.has_parent_path()) {
      p = p.is_absolute() ? p.root_path() : fs::path(".");
      break;
    }
    p = p.parent_path();
  }
  if (::access(p.c_str(), W_OK | X_OK) != 0)
    throw InputError(fmt::format("{}: the folder '{}' is not writable", prefix, p.string()));
}

}  // namespace

void check_creatable_folder(const fs::path& dir, const std::string& what) {
  check_creatable(dir, what + " '" + dir.string() + "'");
}

void check_result_target(const fs::path& dir, const std::string& suite, const std::string& case_id,
                         const std::string& what) {
  const fs::path t = normalized(dir);
  if (is_reserved_staging_name(t.filename().string()))
    throw InputError(
        fmt::format("{} '{}': names of the form '.fbvv-staging-<digits>' are "
                    "reserved for fbvv's staging folders; choose another name",
                    what, dir.string()));
  if (auto why = why_not_replaceable(t, suite, case_id))
    throw InputError(
        fmt::format("{} '{}': refusing to write the result there: {}", what, dir.string(), *why));
  check_creatable(t.has_parent_path() ? t.parent_path() : fs::path("."),
                  what + " '" + dir.string() + "'");
}

}  // namespace fbvv::results
