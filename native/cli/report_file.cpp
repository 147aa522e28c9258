#include "cli/report_file.h"

#include "report/report_html.h"
#include "runner/output_file.h"

namespace hublab::cli {

std::string write_report(const std::filesystem::path& dir, const nlohmann::json& doc) {
  const std::filesystem::path path = dir / "report.html";
  if (!report_built()) return "not written (this hublab was configured without web/node_modules: run scripts/setup.sh, then configure and build again)";
  write_file_atomically(path.string(), report_html(doc));
  return path.string();
}

}  // namespace hublab::cli
