// Verdict rules, enum names and case-folder discovery of the results schema
// (docs/metrics.md). Reading and writing live in case_io.cpp.
#include "results/results.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "common/error.hpp"
#include "results/atomic_dir.hpp"

namespace fbvv::results {

double Metric::allowed() const {
  if (!reference) return 0.0;
  return std::max(tol_abs, tol_rel * std::abs(*reference));
}

Verdict Metric::verdict() const {
  if (comparison == Comparison::info) return Verdict::info;
  // A judged metric needs a finite value, a finite reference and finite,
  // non-negative tolerances; anything else can never be a pass.
  if (!reference) return Verdict::fail;
  if (!std::isfinite(value) || !std::isfinite(*reference)) return Verdict::fail;
  if (!std::isfinite(tol_abs) || !std::isfinite(tol_rel) || tol_abs < 0.0 || tol_rel < 0.0)
    return Verdict::fail;
  const double ref = *reference;
  const double tol = allowed();
  bool ok = false;
  switch (comparison) {
    case Comparison::within:
      ok = std::abs(value - ref) <= tol;
      break;
    case Comparison::upper:
      ok = value <= ref + tol;
      break;
    case Comparison::lower:
      ok = value >= ref - tol;
      break;
    case Comparison::info:
      break;
  }
  return ok ? Verdict::pass : Verdict::fail;
}

Verdict CaseResult::verdict() const {
  if (metrics.empty()) return Verdict::fail;
  for (const auto& m : metrics)
    if (m.verdict() == Verdict::fail) return Verdict::fail;
  return Verdict::pass;
}

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "fail";
    case Verdict::info:
      return "info";
  }
  return "fail";
}

std::string to_string(Comparison c) {
  switch (c) {
    case Comparison::within:
      return "within";
    case Comparison::upper:
      return "upper";
    case Comparison::lower:
      return "lower";
    case Comparison::info:
      return "info";
  }
  return "within";
}

Comparison comparison_from_string(const std::string& s) {
  if (s == "within") return Comparison::within;
  if (s == "upper") return Comparison::upper;
  if (s == "lower") return Comparison::lower;
  if (s == "info") return Comparison::info;
  throw InputError("unknown comparison '" + s + "' (allowed: within, upper, lower, info)");
}

std::vector<std::filesystem::path> find_case_dirs(const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(root, ec))
    throw InputError("results folder '" + root.string() + "' does not exist or is not a folder");
  std::vector<fs::path> dirs;
  auto consider = [&](const fs::path& dir) {
    // Any entry named metrics.json, whatever its type: a FIFO, a folder or a link out of
    // the folder is then refused by the reader instead of leaving the case out silently.
    if (fs::exists(fs::symlink_status(dir / "metrics.json", ec))) dirs.push_back(dir);
  };
  consider(root);
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec);
  if (ec) throw InputError("cannot list results folder '" + root.string() + "': " + ec.message());
  for (const fs::recursive_directory_iterator end; it != end; it.increment(ec)) {
    if (ec) throw InputError("cannot list results folder '" + root.string() + "': " + ec.message());
    // Symbolic links are not followed (the iterator does not descend into them either).
    if (it->is_symlink(ec) || !it->is_directory(ec)) continue;
    // Folders of an unfinished (killed) write are never results.
    if (is_incomplete_write_dir(it->path())) {
      it.disable_recursion_pending();
      continue;
    }
    consider(it->path());
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

}  // namespace fbvv::results
