// Provenance of a result: the build (generated fbvv/build_info.hpp), the host and
// the UTC date of the run.
#include <unistd.h>

#include <ctime>

#include "fbvv/build_info.hpp"
#include "results/provenance_json.hpp"
#include "results/results.hpp"

namespace fbvv::results {

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

namespace {

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

}  // namespace

Provenance current_provenance(const std::string& case_sha256, int threads) {
  Provenance p;
  p.git_commit = build_info::git_commit;
  p.compiler = build_info::compiler;
  p.cxx_flags = build_info::cxx_flags;
  p.build_type = build_info::build_type;
  p.fbvv_version = build_info::version;
  p.date_utc = utc_now_iso8601();
  p.host = host_name();
  p.case_sha256 = case_sha256;
  p.threads = threads;
  return p;
}

}  // namespace fbvv::results
