// report.html: one self-contained file (the web report page with uPlot, its
// script and styles inlined, and the summary inside) that draws an
// experiment's figures and tables in any browser, with no server and nothing
// beside it. web/src/report.html is the same page, reading a summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace hublab::cli {

// The report page with an empty summary slot (generated at build time by
// cmake/EmbedReport.cmake); empty when the build had no web/node_modules (uPlot).
std::string_view report_template();
// Whether this build has the report page.
inline bool report_built() { return !report_template().empty(); }

// The page with `summary` (summary.json's document) in its slot.
std::string report_html(const nlohmann::json& summary);

}  // namespace hublab::cli
