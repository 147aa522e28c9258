#include "report/summary_table.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "report/paper_reference.h"

namespace hublab::cli {
namespace {

std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

}  // namespace

void print_summary_table(std::ostream& out, const ExperimentSummary& s, const Scenario& sc) {
  const bool paper = sc.name == "paper-recommendation";
  const std::size_t runs = s.policies.empty() || s.tasks.empty() ? 0 : s.policies[0].episodes / s.tasks.size();
  out << "scenario " << sc.name << ": " << s.tasks.size() << " tasks x " << runs << " runs x " << s.steps
      << " steps; mean +- SE over task means" << (paper ? "; [paper] from PROTOCOL.md section 3" : "") << "\n\n";
  int width = 8;
  for (const auto& p : s.policies) width = std::max(width, static_cast<int>(p.label.size()));
  char line[1024];
  std::snprintf(line, sizeof line, "%-*s  %-16s %-8s %-7s %-7s %-13s %s\n", width, "policy", "discounted", "paper", "ret/max",
                "best100", "queries/1st100", "teacher split");
  out << line;
  for (const auto& p : s.policies) {
    const auto& d = p.metric("discounted_return");
    std::string split;
    for (double share : p.teacher_share) {
      if (!split.empty()) split += "/";
      split += format("%.0f", 100.0 * share);
    }
    if (p.metric("query_frac").mean == 0.0) split = "none";
    else split += " %";
    std::string ref = "";
    if (paper)
      if (auto n = paper_numbers_for(parse_policy_spec(p.label))) ref = format("%.1f", n->discounted);
    std::snprintf(line, sizeof line, "%-*s  %-16s %-8s %-7s %-7s %-13s %s\n", width, p.label.c_str(),
                  format("%.1f +- %.1f", d.mean, d.se_task).c_str(), ref.c_str(),
                  format("%.3f", p.metric("return_over_max").mean).c_str(),
                  format("%.3f", p.metric("best_arm_frac_last100").mean).c_str(),
                  format("%.3f/%.3f", p.metric("query_frac").mean, p.metric("query_frac_first100").mean).c_str(),
                  split.c_str());
    out << line;
  }
  if (paper) {
    out << "\npaper rows matched:";
    for (const auto& p : s.policies)
      if (auto n = paper_numbers_for(parse_policy_spec(p.label)))
        out << "\n  " << p.label << " ~ " << n->row << ": " << format("%.1f +- %.1f", n->discounted, n->discounted_se)
            << " discounted, " << format("%.3f ret/max, %.3f best100", n->return_over_max, n->best_arm_last100)
            << format(", queries %.3f/%.3f", n->query_all, n->query_first100);
    out << "\n";
  }
}

}  // namespace hublab::cli
