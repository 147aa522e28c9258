#include "report/sweep_report.h"

#include <sstream>

#include "api/version.h"
#include "report/table.h"

namespace hublab::cli {
std::string multiplier_label(double m) {
  std::ostringstream s;
  s << "x" << m;
  return s.str();
}

nlohmann::ordered_json sweep_json(const CostSweep& w) {
  nlohmann::ordered_json doc{{"kind", "cost-sweep"}, {"scenario", w.scenario->name}, {"multipliers", w.multipliers}, {"base_costs", w.base_costs},
                             {"policy_order", w.policies}, {"hublab_version", kVersion}};
  std::vector<std::string> teachers;
  for (const auto& t : w.scenario->teachers) teachers.push_back(t.name);
  doc["teachers"] = teachers;
  if (!w.summaries.empty()) {
    doc["tasks"] = w.summaries.front().tasks.size();
    doc["runs"] = w.runs;
    doc["steps"] = w.summaries.front().steps;
  }
  nlohmann::ordered_json policies = nlohmann::ordered_json::object();
  for (const auto& p : w.policies) {
    nlohmann::ordered_json row{{"discounted_return", nlohmann::json::array()}, {"se", nlohmann::json::array()}, {"queries_per_episode", nlohmann::json::array()},
                               {"best_arm_frac", nlohmann::json::array()}, {"teacher_share", nlohmann::json::array()}};
    for (const auto& s : w.summaries) {
      const PolicySummary* ps = s.find(p);
      const Stat& d = ps->metric("discounted_return");
      row["discounted_return"].push_back(d.mean);
      row["se"].push_back(d.reported_se());
      row["queries_per_episode"].push_back(ps->metric("query_frac").mean * static_cast<double>(s.steps));
      row["best_arm_frac"].push_back(ps->metric("best_arm_frac").mean);
      row["teacher_share"].push_back(ps->teacher_share);
    }
    policies[p] = row;
  }
  doc["policies"] = policies;
  return doc;
}

void print_sweep_table(std::ostream& out, const CostSweep& w) {
  out << "Cost sweep on " << w.scenario->name << ": teacher costs";
  for (double c : w.base_costs) out << " " << c;
  const std::size_t tasks = w.summaries.empty() ? 0 : w.summaries.front().tasks.size();
  out << " times the multiplier; mean discounted return +- " << reported_se_name(tasks) << ", and queries per episode\n\n";
  TableRows rows(1, {"policy"});
  for (double m : w.multipliers) rows[0].push_back(multiplier_label(m));
  for (const auto& p : w.policies) {
    rows.push_back({p});
    for (const auto& s : w.summaries) {
      const PolicySummary* ps = s.find(p);
      const Stat& d = ps->metric("discounted_return");
      rows.back().push_back(cell("%.1f +- %.1f", d.mean, d.reported_se()) + cell(" (%.1f q)", ps->metric("query_frac").mean * static_cast<double>(s.steps)));
    }
  }
  render_table(out, rows, TableFormat::Markdown);
}

}  // namespace hublab::cli
