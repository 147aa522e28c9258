#include "report/summary_table.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "report/paper_reference.h"
#include "report/table.h"

namespace hublab::cli {
namespace {

// The table as cells, then rendered as aligned text or as Markdown.
TableRows table_rows(const ExperimentSummary& s, bool paper) {
  const PolicySummary* oracle = s.find("oracle");
  TableRows rows;
  rows.push_back({"policy", "discounted", "paper", "/oracle", "ret/max", "best100", "queries/1st100", "teacher split %"});
  for (const auto& p : s.policies) {
    const auto& d = p.metric("discounted_return");
    std::string split;
    for (double share : p.teacher_share) {
      if (!split.empty()) split += "/";
      split += cell("%.0f", 100.0 * share);
    }
    if (p.metric("query_frac").mean == 0.0) split = "none";
    std::string ref;
    if (paper)
      if (auto n = paper_numbers_for(parse_policy_spec(p.label))) ref = cell("%.1f", n->discounted);
    const double o = oracle ? oracle->metric("discounted_return").mean : 0.0;
    rows.push_back({p.label, cell("%.1f +- %.1f", d.mean, d.reported_se()), ref, o > 0 ? cell("%.3f", d.mean / o) : "",
                    cell("%.3f", p.metric("return_over_max").mean), cell("%.3f", p.metric("best_arm_frac_last100").mean),
                    cell("%.3f/%.3f", p.metric("query_frac").mean, p.metric("query_frac_first100").mean), split});
  }
  if (!paper)  // a "paper" column only where the paper has the figures (paper_figures_apply)
    for (auto& row : rows) row.erase(row.begin() + 2);
  return rows;
}

}  // namespace

void print_summary_table(std::ostream& out, const ExperimentSummary& s, const Scenario& sc, TableFormat f) {
  const bool paper = paper_figures_apply(sc, s.tasks, s.steps);
  const std::size_t runs = s.policies.empty() || s.tasks.empty() ? 0 : s.policies[0].episodes / s.tasks.size();
  out << "scenario " << sc.name << ": " << s.tasks.size() << " tasks x " << runs << " runs x " << s.steps
      << " steps; discounted return mean +- " << reported_se_name(s.tasks.size()) << (paper ? "; paper: PROTOCOL.md section 3" : "")
      << "\n\n";
  render_table(out, table_rows(s, paper), f);
  const char* bullet = f == TableFormat::Markdown ? "- " : "  ";
  if (paper) {
    out << "\npaper rows matched:\n";
    for (const auto& p : s.policies)
      if (auto n = paper_numbers_for(parse_policy_spec(p.label)))
        out << bullet << p.label << " ~ " << n->row << ": " << cell("%.1f +- %.1f", n->discounted, n->discounted_se)
            << " discounted, " << cell("%.3f ret/max, %.3f best100", n->return_over_max, n->best_arm_last100)
            << cell(", queries %.3f/%.3f", n->query_all, n->query_first100) << "\n";
  }
  // Paired by task: the first ATS policy with posterior leaves (or else the first policy) against every other.
  const PolicySummary* ref = nullptr;
  for (const auto& p : s.policies)
    if (!ref && p.label.rfind("ats-posterior", 0) == 0) ref = &p;
  if (!ref && !s.policies.empty()) ref = &s.policies.front();
  if (ref && s.tasks.size() > 1 && s.policies.size() > 1) {
    out << "\npaired by task, discounted return, " << ref->label << " minus:\n";
    for (const auto& d : s.paired) {
      if (d.metric != "discounted_return" || (d.a != ref->label && d.b != ref->label)) continue;
      const bool first = d.a == ref->label;
      out << bullet << (first ? d.b : d.a) << ": " << cell("%+.1f +- %.1f", first ? d.mean : -d.mean, d.se) << " (better on "
          << (first ? d.a_better : d.n_tasks - d.a_better) << "/" << d.n_tasks << " tasks)\n";
    }
  }
}

}  // namespace hublab::cli
