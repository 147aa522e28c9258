// report.html beside an experiment's (or study's) summary, when this hublab has
// the report page built in: a CLI configured without web/node_modules (a
// native-only install, a cluster node without npm) has none, and says so
// where the report's path would be printed.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace hublab::cli {

// Writes dir/report.html for `doc` (what summary.json or the study's JSON
// holds). Returns what to print after "report: ": its path, or why there is none.
std::string write_report(const std::filesystem::path& dir, const nlohmann::json& doc);

}  // namespace hublab::cli
