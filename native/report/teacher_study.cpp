#include "report/teacher_study.h"

#include <cmath>

#include "api/version.h"
#include "report/table.h"

namespace hublab::cli {
namespace {

// The paired difference by task of two per-task mean vectors (tasks where both have a mean).
struct Paired {
  double mean = 0.0, se = 0.0;
  int a_better = 0, n = 0;
};

Paired paired(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> diffs;
  Paired p;
  for (std::size_t t = 0; t < a.size() && t < b.size(); ++t) {
    if (std::isnan(a[t]) || std::isnan(b[t])) continue;
    diffs.push_back(a[t] - b[t]);
    p.a_better += a[t] > b[t];
  }
  p.mean = mean_of(diffs);
  p.se = standard_error(diffs);
  p.n = static_cast<int>(diffs.size());
  return p;
}

// The share of a policy's queries after step `after` that the expert answered (NaN without such queries).
double expert_share_after(const ExperimentSummary& s, const PolicySummary& p, int arms, int after) {
  const Curves& c = p.curves;
  const auto expert = static_cast<std::size_t>(arms + s.expert_teacher);  // its step code (EpisodeRecord::codes)
  double queries = 0.0, expert_queries = 0.0;
  for (std::size_t j = 0; j < c.t.size(); ++j) {
    if (c.t[j] <= after) continue;
    const double width = c.t[j] - (j == 0 ? 0 : c.t[j - 1]);
    queries += c.query[j] * width;
    expert_queries += c.action[expert][j] * width;
  }
  return queries > 0.0 ? expert_queries / queries : std::nan("");
}

// At each curve point, the share of the queries asked so far (each point's rate times its width) that the expert answered.
std::vector<double> expert_share_so_far(const ExperimentSummary& s, const PolicySummary& p, int arms) {
  const Curves& c = p.curves;
  const auto expert = static_cast<std::size_t>(arms + s.expert_teacher);
  std::vector<double> out;
  double queries = 0.0, expert_queries = 0.0;
  for (std::size_t j = 0; j < c.t.size(); ++j) {
    const double width = c.t[j] - (j == 0 ? 0 : c.t[j - 1]);
    queries += c.query[j] * width;
    expert_queries += c.action[expert][j] * width;
    out.push_back(queries > 0.0 ? expert_queries / queries : std::nan(""));
  }
  return out;
}

nlohmann::ordered_json number_or_null(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); }

const TeacherStudyVariant* variant(const TeacherStudy& study, bool hidden, bool chosen) {
  for (const auto& v : study.variants)
    if (v.hidden == hidden && v.chosen == chosen) return &v;
  return nullptr;
}

}  // namespace

std::vector<TeacherStudyVariant> teacher_study_variants() {
  return {{"known-profile", false, false, {}}, {"hidden-profile", true, false, {}}, {"known-agent", false, true, {}}, {"hidden-agent", true, true, {}}};
}

nlohmann::ordered_json teacher_study_json(const TeacherStudy& study) {
  const ExperimentSummary& first = study.variants.front().summary;
  nlohmann::ordered_json doc{{"kind", "unknown-teachers"}, {"scenario", study.scenario->name}, {"hublab_version", kVersion},
                             {"candidates", study.candidates}, {"policy_order", study.policies}, {"reference", study.reference},
                             {"runs", study.runs}, {"tasks", first.tasks.size()}, {"steps", first.steps}};
  std::vector<std::string> teachers;
  for (const auto& t : study.scenario->teachers) teachers.push_back(t.name);
  doc["teachers"] = teachers;
  doc["expert_teacher"] = teachers[static_cast<std::size_t>(first.expert_teacher)];
  const PolicySummary* reference = variant(study, false, false)->summary.find(study.reference);
  const double reference_return = reference ? reference->metric("discounted_return").mean : std::nan("");
  doc["variants"] = nlohmann::ordered_json::array();
  for (const auto& v : study.variants) {
    nlohmann::ordered_json policies = nlohmann::ordered_json::object();
    for (const auto& label : study.policies) {
      const PolicySummary* p = v.summary.find(label);
      const Stat& d = p->metric("discounted_return");
      nlohmann::ordered_json j{{"discounted_return", d.mean}, {"se", d.reported_se()}, {"ratio_to_reference", number_or_null(d.mean / reference_return)},
                               {"queries_per_episode", p->metric("query_frac").mean * v.summary.steps},
                               {"expert_share", number_or_null(p->teacher_share.empty() || p->metric("query_frac").mean == 0.0 ? std::nan("")
                                                                                                   : p->teacher_share[static_cast<std::size_t>(v.summary.expert_teacher)])},
                               {"expert_share_after_100", number_or_null(expert_share_after(v.summary, *p, study.scenario->num_arms(), 100))}};
      if (v.hidden && !p->curves.true_beta_probability.empty()) {
        const auto& expert = p->curves.true_beta_probability[static_cast<std::size_t>(v.summary.expert_teacher)];
        j["true_beta_probability_final"] = number_or_null(expert.empty() ? std::nan("") : expert.back());
        nlohmann::ordered_json share = nlohmann::ordered_json::array();
        for (double x : expert_share_so_far(v.summary, *p, study.scenario->num_arms())) share.push_back(number_or_null(x));
        j["curves"] = {{"t", p->curves.t}, {"expert_share_so_far", share}, {"true_beta_probability", p->curves.true_beta_probability}};
      }
      policies[label] = j;
    }
    doc["variants"].push_back({{"name", v.name}, {"hidden", v.hidden}, {"chosen", v.chosen}, {"policies", policies}});
  }
  doc["paired"] = nlohmann::ordered_json::array();
  const auto add_pairs = [&](const TeacherStudyVariant* a, const TeacherStudyVariant* b) {
    for (const auto& label : study.policies) {
      const Paired p = paired(a->summary.find(label)->task_discounted, b->summary.find(label)->task_discounted);
      doc["paired"].push_back({{"policy", label}, {"a", a->name}, {"b", b->name}, {"mean", p.mean}, {"se", p.se}, {"a_better", p.a_better}, {"n_tasks", p.n}});
    }
  };
  add_pairs(variant(study, true, false), variant(study, false, false));  // what hiding the betas costs
  add_pairs(variant(study, true, true), variant(study, false, true));
  add_pairs(variant(study, false, true), variant(study, false, false));  // what choosing the questions gains
  add_pairs(variant(study, true, true), variant(study, true, false));
  return doc;
}

void print_teacher_study_table(std::ostream& out, const TeacherStudy& study) {
  const nlohmann::ordered_json doc = teacher_study_json(study);
  out << "Unknown teachers on " << study.scenario->name << ": " << doc["tasks"].get<std::size_t>() << " tasks x " << study.runs << " runs x "
      << doc["steps"].get<int>() << " steps; hidden betas among " << number_list(study.candidates) << "; expert "
      << doc["expert_teacher"].get<std::string>() << ". Discounted return +- " << reported_se_name(doc["tasks"].get<std::size_t>()) << ", its share of " << study.reference
      << "'s with betas known and profile questions, queries per episode, and the expert's share of them (all; after step 100)\n\n";
  TableRows rows(1, {"policy"});
  for (const auto& v : study.variants) rows[0].push_back(v.name);
  const auto share = [](const nlohmann::ordered_json& x) { return x.is_null() ? std::string("-") : cell("%.0f%%", 100.0 * x.get<double>()); };
  for (const auto& label : study.policies) {
    rows.push_back({label});
    for (const auto& v : doc["variants"]) {
      const auto& p = v["policies"][label];
      const std::string ratio = p["ratio_to_reference"].is_null() ? "" : cell(" (%.3f)", p["ratio_to_reference"].get<double>());
      rows.back().push_back(cell("%.1f +- %.1f", p["discounted_return"].get<double>(), p["se"].get<double>()) + ratio +
                            cell(", %.1f q, ", p["queries_per_episode"].get<double>()) + share(p["expert_share"]) + "; " + share(p["expert_share_after_100"]));
    }
  }
  render_table(out, rows, TableFormat::Markdown);
  out << "\nPaired by task, discounted return (a - b):\n\n";
  TableRows pairs = {{"policy", "a - b", "mean +- SE", "a better"}};
  for (const auto& d : doc["paired"])
    pairs.push_back({d["policy"].get<std::string>(), d["a"].get<std::string>() + " - " + d["b"].get<std::string>(),
                     cell("%+.1f +- %.1f", d["mean"].get<double>(), d["se"].get<double>()),
                     std::to_string(d["a_better"].get<int>()) + "/" + std::to_string(d["n_tasks"].get<int>())});
  render_table(out, pairs, TableFormat::Markdown);
}

}  // namespace hublab::cli
