#include "report/report_html.h"

#include <stdexcept>

namespace hublab::cli {

std::string report_html(const nlohmann::json& summary) {
  static constexpr std::string_view slot = R"(<script id="hublab-summary" type="application/json"></script>)";
  const std::string_view page = report_template();
  const std::size_t at = page.find(slot);
  if (at == std::string_view::npos) throw std::logic_error("report template: no summary slot");
  // Inside a <script> element only "</" can end it early: JSON allows "<\/" for "</".
  const std::string json = summary.dump();
  const std::size_t end = at + slot.size() - std::string_view("</script>").size();
  std::string out;
  out.reserve(page.size() + json.size() + 64);
  out.append(page.substr(0, end));
  for (std::size_t i = 0; i < json.size(); ++i) {
    out.push_back(json[i]);
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out.push_back('\\');
  }
  out.append(page.substr(end));
  return out;
}

}  // namespace hublab::cli
