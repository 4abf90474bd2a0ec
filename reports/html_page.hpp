// The report as one self-contained HTML page (index.html): summary table, then per
// case its description, metric table, figures and provenance. Every string from the
// results is HTML-escaped.
#pragma once
#include <string>

#include "reports/report_model.hpp"

namespace fbvv::report {

std::string html_page(const ReportModel& m);

}  // namespace fbvv::report
