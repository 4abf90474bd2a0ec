// Registry of verification cases. Each case lives in verification/cases/<id>.cpp
// (id with '-' written as '_') and registers itself with FBVV_VERIFICATION_CASE;
// CMake adds one CTest test per file, labelled `verification`.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "results/results.hpp"

namespace fbvv::verification {

struct Context {
  std::filesystem::path output_dir;  ///< the case's own result folder (for extra files)
};

/// A case fills suite-independent fields (title, description, metrics, series,
/// plots); the runner stamps suite, case_id, provenance and wall time.
using CaseFunction = std::function<results::CaseResult(const Context&)>;

struct CaseInfo {
  std::string id;     ///< e.g. "contact-hooke"
  std::string title;  ///< one line
  CaseFunction run;
};

/// All registered cases, sorted by id.
const std::vector<CaseInfo>& all_cases();

struct Registrar {
  Registrar(std::string id, std::string title, CaseFunction run);
};

}  // namespace fbvv::verification

#define FBVV_VERIFICATION_CASE_CAT2(a, b) a##b
#define FBVV_VERIFICATION_CASE_CAT(a, b) FBVV_VERIFICATION_CASE_CAT2(a, b)
/// FBVV_VERIFICATION_CASE("contact-hooke", "Head-on linear spring-dashpot impacts", run_fn);
#define FBVV_VERIFICATION_CASE(id, title, fn)                                                    \
  static const ::fbvv::verification::Registrar FBVV_VERIFICATION_CASE_CAT(fbvv_case_, __LINE__)( \
      id, title, fn)
