// The report as Markdown (summary.md): the same content as index.html, every string
// from the results escaped so it shows literally (no table breaks, code spans, HTML).
#pragma once
#include <string>

#include "reports/report_model.hpp"

namespace fbvv::report {

std::string markdown_page(const ReportModel& m);

}  // namespace fbvv::report
