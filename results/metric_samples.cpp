// Reading, writing and checking a metric's samples (see metric_samples.hpp).
#include "results/metric_samples.hpp"

#include <cmath>

#include "common/error.hpp"

namespace fbvv::results {
namespace {

[[noreturn]] void bad(const std::string& where, const std::string& key, const std::string& metric,
                      const std::string& problem) {
  throw InputError(where + ": key '" + key + "' (metric '" + metric + "'): " + problem);
}

}  // namespace

void check_metric_samples(const std::vector<double>& samples, const std::string& where,
                          const std::string& key, const std::string& metric) {
  if (samples.empty()) return;
  if (samples.size() < 2)
    bad(where, key, metric,
        "a metric's samples need at least 2 values (one seed has no spread; leave the "
        "samples out instead)");
  if (samples.size() > max_metric_samples)
    bad(where, key, metric,
        std::to_string(samples.size()) + " samples exceed the limit of " +
            std::to_string(max_metric_samples));
  for (std::size_t k = 0; k < samples.size(); ++k)
    if (!std::isfinite(samples[k]))
      bad(where, key + "[" + std::to_string(k) + "]", metric,
          "samples must be finite numbers (a seed that failed is left out and counted "
          "elsewhere)");
}

std::vector<double> read_metric_samples(const Json& j, const std::string& where,
                                        const std::string& key, const std::string& metric) {
  if (!j.is_array())
    bad(where, key, metric, std::string("expected an array of numbers, got ") + j.type_name());
  if (j.size() > max_metric_samples)
    bad(where, key, metric,
        std::to_string(j.size()) + " samples exceed the limit of " +
            std::to_string(max_metric_samples));
  std::vector<double> out;
  out.reserve(j.size());
  for (std::size_t k = 0; k < j.size(); ++k) {
    if (!j[k].is_number())
      bad(where, key + "[" + std::to_string(k) + "]", metric,
          std::string("samples must be finite numbers, got ") +
              (j[k].is_string() ? "the string \"" + j[k].get<std::string>().substr(0, 40) + "\""
                                : std::string(j[k].type_name())));
    out.push_back(j[k].get<double>());
  }
  if (out.empty()) bad(where, key, metric, "an empty samples array (leave the key out instead)");
  check_metric_samples(out, where, key, metric);
  return out;
}

Json metric_samples_json(const std::vector<double>& samples) {
  Json a = Json::array();
  for (double v : samples) a.push_back(v);
  return a;
}

}  // namespace fbvv::results
