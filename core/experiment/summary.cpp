#include "experiment/summary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "experiment/metrics.h"
#include "scenario/grid.h"

namespace hublab {

double mean_of(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double standard_error(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = mean_of(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()));
}

double quantile(std::vector<double> x, double q) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const double pos = q * static_cast<double>(x.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (pos - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

const Stat& PolicySummary::metric(const std::string& name) const {
  for (const auto& [n, s] : metrics)
    if (n == name) return s;
  throw std::out_of_range("no metric " + name);
}

const PolicySummary* ExperimentSummary::find(const std::string& label) const {
  for (const auto& p : policies)
    if (p.label == label) return &p;
  return nullptr;
}

namespace {

struct TaskFacts {
  std::vector<double> arm_values;
  double best = 0.0;
  std::vector<double> utility;
};

Spread spread_of(const std::vector<double>& x) {
  return {mean_of(x), quantile(x, 0.5), quantile(x, 0.25), quantile(x, 0.75), static_cast<int>(x.size())};
}

}  // namespace

ExperimentSummary summarize(const Scenario& sc, const std::vector<Task>& tasks, const std::vector<std::string>& labels,
                            int steps, const std::vector<EpisodeRecord>& records) {
  const HypothesisGrid grid(sc);
  const int k_arms = sc.num_arms();
  const int n_codes = k_arms + sc.num_teachers();
  std::map<std::string, std::size_t> task_index, policy_index;
  std::vector<TaskFacts> facts;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    task_index[tasks[t].name] = t;
    const HubState s = grid.state_of(tasks[t]);
    TaskFacts f;
    for (int k = 0; k < k_arms; ++k) f.arm_values.push_back(grid.arm_value(s, k));
    f.best = *std::max_element(f.arm_values.begin(), f.arm_values.end());
    f.utility = tasks[t].utility;
    facts.push_back(std::move(f));
  }
  for (std::size_t p = 0; p < labels.size(); ++p) policy_index[labels[p]] = p;

  ExperimentSummary out;
  out.steps = steps;
  out.discount = sc.discount;
  out.unknown_betas = grid.has_unknown_betas();
  for (int m = 0; m < sc.num_teachers(); ++m)
    if (out.expert_teacher < 0 || sc.teachers[static_cast<std::size_t>(m)].beta > sc.teachers[static_cast<std::size_t>(out.expert_teacher)].beta)
      out.expert_teacher = m;
  const std::size_t expert_code = static_cast<std::size_t>(k_arms + out.expert_teacher);
  for (const auto& t : tasks) out.tasks.push_back(t.name);

  // values[p][metric][task] -> per-episode values
  const auto& metrics = metric_table();
  const std::size_t nm = metrics.size();
  std::vector<std::vector<std::vector<std::vector<double>>>> values(
      labels.size(), std::vector<std::vector<std::vector<double>>>(nm, std::vector<std::vector<double>>(tasks.size())));
  std::vector<PolicySummary> summaries(labels.size());
  std::vector<std::vector<double>> queries_by_teacher(labels.size(), std::vector<double>(static_cast<std::size_t>(sc.num_teachers()), 0.0));
  const int bin = curve_bin_width(steps);
  const auto points = static_cast<std::size_t>((steps + bin - 1) / bin);
  for (std::size_t p = 0; p < labels.size(); ++p) {
    auto& c = summaries[p].curves;
    summaries[p].label = labels[p];
    for (std::size_t j = 0; j < points; ++j) c.t.push_back(std::min(steps, static_cast<int>(j + 1) * bin));
    for (auto* v : {&c.expected_reward, &c.discounted_cumulative, &c.best_arm, &c.query}) v->assign(points, 0.0);
    c.action.assign(static_cast<std::size_t>(n_codes), std::vector<double>(points, 0.0));
    if (out.unknown_betas)
      for (const auto& t : sc.teachers) c.true_beta_probability.emplace_back(t.beta_unknown() ? points : 0, 0.0);
  }

  const int window = std::min(100, steps);
  for (const auto& rec : records) {
    const auto pi = policy_index.find(rec.policy);
    const auto ti = task_index.find(rec.task);
    if (pi == policy_index.end()) throw std::invalid_argument("record of unknown policy " + rec.policy);
    if (ti == task_index.end()) throw std::invalid_argument("record of unknown task " + rec.task);
    if (static_cast<int>(rec.codes.size()) != steps) throw std::invalid_argument("record with a step count other than the experiment's");
    if (rec.true_beta_probability.size() != (out.unknown_betas ? sc.teachers.size() : 0))
      throw std::invalid_argument("record without one list of probabilities of the true beta per teacher (some betas are unknown) or with them (none is)");
    for (std::size_t m = 0; m < rec.true_beta_probability.size(); ++m)
      if (rec.true_beta_probability[m].size() != (sc.teachers[m].beta_unknown() ? rec.codes.size() : 0))
        throw std::invalid_argument("record without one probability of " + sc.teachers[m].name + "'s true beta per step");
    const TaskFacts& f = facts[ti->second];
    PolicySummary& ps = summaries[pi->second];
    ++ps.episodes;
    EpisodeOutcome o{rec, f.utility, f.arm_values, f.best, steps, window};
    double g = 1.0;
    for (int t = 0; t < steps; ++t) {
      const int code = rec.codes[static_cast<std::size_t>(t)];
      if (code < 0 || code >= n_codes) throw std::invalid_argument("record with an invalid step code");
      const bool arm = code < k_arms;
      const double r = arm ? f.arm_values[static_cast<std::size_t>(code)] : -sc.teachers[static_cast<std::size_t>(code - k_arms)].cost;
      const bool best = arm && std::abs(r - f.best) <= 1e-12;
      g *= sc.discount;
      o.discounted += g * r;
      o.undiscounted += r;
      const auto ts = static_cast<std::size_t>(t / bin);
      ps.curves.expected_reward[ts] += r;
      if (t + 1 == ps.curves.t[ts]) ps.curves.discounted_cumulative[ts] += o.discounted;
      ps.curves.best_arm[ts] += best ? 1.0 : 0.0;
      ps.curves.query[ts] += arm ? 0.0 : 1.0;
      ps.curves.action[static_cast<std::size_t>(code)][ts] += 1.0;
      for (std::size_t m = 0; m < rec.true_beta_probability.size(); ++m)
        if (!rec.true_beta_probability[m].empty()) ps.curves.true_beta_probability[m][ts] += rec.true_beta_probability[m][static_cast<std::size_t>(t)];
      if (!arm) queries_by_teacher[pi->second][static_cast<std::size_t>(code - k_arms)] += 1.0;
      o.best_all += best;
      o.query_all += !arm;
      if (t < window) {
        o.best_first += best;
        o.query_first += !arm;
      }
      if (t >= steps - window) {
        o.best_last += best;
        o.query_last += !arm;
      }
    }
    for (std::size_t m = 0; m < nm; ++m) {
      const double value = metrics[m].value(o);
      if (!std::isnan(value)) values[pi->second][m][ti->second].push_back(value);
    }
  }

  const std::size_t discounted = metric_index("discounted_return"), utility_l2 = metric_index("utility_l2"),
                    arm_value_l2 = metric_index("arm_value_l2");
  for (std::size_t p = 0; p < labels.size(); ++p) {
    PolicySummary& ps = summaries[p];
    const double n = std::max(1, ps.episodes);
    Curves& c = ps.curves;
    for (std::size_t j = 0; j < c.t.size(); ++j) {
      const double in_bin = n * (c.t[j] - (j == 0 ? 0 : c.t[j - 1]));  // episodes x steps averaged into point j
      c.discounted_cumulative[j] /= n;
      for (auto* v : {&c.expected_reward, &c.best_arm, &c.query}) (*v)[j] /= in_bin;
      for (auto& row : c.action) row[j] /= in_bin;
      if (out.unknown_betas) {
        for (auto& row : c.true_beta_probability)
          if (!row.empty()) row[j] /= in_bin;
        c.expert_share.push_back(c.query[j] > 0.0 ? c.action[expert_code][j] / c.query[j] : std::nan(""));
      }
    }
    for (std::size_t m = 0; m < nm; ++m) {
      std::vector<double> task_means, all;
      for (const auto& per_task : values[p][m]) {
        if (per_task.empty()) continue;
        task_means.push_back(mean_of(per_task));
        all.insert(all.end(), per_task.begin(), per_task.end());
      }
      ps.metrics.emplace_back(metrics[m].name, Stat{mean_of(all), standard_error(task_means), standard_error(all),
                                                    static_cast<int>(task_means.size()), static_cast<int>(all.size())});
      if (m == utility_l2) ps.utility_l2 = spread_of(all);
      if (m == arm_value_l2) ps.arm_value_l2 = spread_of(all);
    }
    for (const auto& per_task : values[p][discounted]) ps.task_discounted.push_back(per_task.empty() ? std::nan("") : mean_of(per_task));
    double total_q = 0.0;
    for (double q : queries_by_teacher[p]) total_q += q;
    for (double q : queries_by_teacher[p]) {
      ps.teacher_share.push_back(total_q > 0 ? q / total_q : 0.0);
      ps.mean_queries.push_back(q / n);
    }
  }

  for (std::size_t a = 0; a < labels.size(); ++a)
    for (std::size_t b = a + 1; b < labels.size(); ++b)
      for (std::size_t m = 0; m < nm; ++m) {
        if (!metrics[m].paired) continue;
        PairedDifference d{labels[a], labels[b], metrics[m].name};
        std::vector<double> diffs;
        for (std::size_t t = 0; t < tasks.size(); ++t) {
          if (values[a][m][t].empty() || values[b][m][t].empty()) continue;
          const double diff = mean_of(values[a][m][t]) - mean_of(values[b][m][t]);
          diffs.push_back(diff);
          d.a_better += diff > 0;
        }
        d.mean = mean_of(diffs);
        d.se = standard_error(diffs);
        d.n_tasks = static_cast<int>(diffs.size());
        out.paired.push_back(d);
      }
  out.policies = std::move(summaries);
  return out;
}

int curve_bin_width(int steps) { return std::max(1, (steps + kMaxCurvePoints - 1) / kMaxCurvePoints); }

nlohmann::json summary_to_json(const ExperimentSummary& s, const Scenario& sc) {
  using nlohmann::json;
  json doc;
  doc["scenario"] = sc.name;
  doc["steps"] = s.steps;
  doc["discount"] = s.discount;
  doc["tasks"] = s.tasks;
  doc["step_codes"] = json::array();
  for (const auto& a : sc.arms) doc["step_codes"].push_back("pull " + a);
  for (const auto& t : sc.teachers) doc["step_codes"].push_back("ask " + t.name);
  doc["conventions"] = {
      {"discounted_return", metric_table()[metric_index("discounted_return")].meaning},
      {"se_task", "sd of the per-task means / sqrt(number of tasks)"},
      {"curves", "per-step means over all episodes, unsmoothed (the paper smooths with a trailing 10-step mean); past " +
                     std::to_string(kMaxCurvePoints) + " steps, one point per bin of curve_bin steps (the mean over the bin; "
                     "discounted_cumulative at its last step), curve_t the last step of each point"}};
  for (const auto& m : metric_table()) doc["conventions"]["metrics"][m.name] = m.meaning;  // what each metric of policies.*.metrics is
  doc["curve_bin"] = curve_bin_width(s.steps);
  if (s.unknown_betas) {
    doc["unknown_betas"] = true;
    doc["expert_teacher"] = sc.teachers[static_cast<std::size_t>(s.expert_teacher)].name;
    doc["conventions"]["true_beta_probability"] = "per teacher (empty for a known beta), per point: the agents' mean exact posterior probability of its true beta";
    doc["conventions"]["expert_share"] = "per point, the share of queries that went to expert_teacher (the highest true beta); null without queries";
  }
  json policies = json::object();
  for (const auto& p : s.policies) {
    json pj;
    pj["episodes"] = p.episodes;
    for (const auto& [name, st] : p.metrics)
      pj["metrics"][name] = {{"mean", st.mean}, {"se_task", st.se_task}, {"se_episode", st.se_episode},
                             {"n_tasks", st.n_tasks}, {"n_episodes", st.n_episodes}};
    pj["teacher_share"] = p.teacher_share;
    pj["mean_queries_per_teacher"] = p.mean_queries;
    // What the queries cost per episode, in the scenario's units (teacher costs x queries).
    double spent = 0.0;
    for (std::size_t m = 0; m < p.mean_queries.size() && m < sc.teachers.size(); ++m) spent += p.mean_queries[m] * sc.teachers[m].cost;
    pj["mean_query_cost"] = spent;
    for (const auto& [key, sp] : {std::pair{"utility_l2", p.utility_l2}, std::pair{"arm_value_l2", p.arm_value_l2}})
      pj["l2"][key] = {{"mean", sp.mean}, {"median", sp.median}, {"q25", sp.q25}, {"q75", sp.q75}, {"n", sp.n}};
    pj["task_discounted_return"] = json::object();
    for (std::size_t t = 0; t < s.tasks.size(); ++t)
      pj["task_discounted_return"][s.tasks[t]] = std::isnan(p.task_discounted[t]) ? json(nullptr) : json(p.task_discounted[t]);
    if (!p.curves.t.empty() && doc.find("curve_t") == doc.end()) doc["curve_t"] = p.curves.t;
    pj["curves"] = {{"expected_reward", p.curves.expected_reward},
                    {"discounted_cumulative", p.curves.discounted_cumulative},
                    {"best_arm", p.curves.best_arm},
                    {"query", p.curves.query},
                    {"action", p.curves.action}};
    if (s.unknown_betas) {
      pj["curves"]["true_beta_probability"] = p.curves.true_beta_probability;
      json share = json::array();  // NaN (a point without queries) as null
      for (double x : p.curves.expert_share) share.push_back(std::isnan(x) ? json(nullptr) : json(x));
      pj["curves"]["expert_share"] = share;
    }
    policies[p.label] = pj;
  }
  doc["policies"] = policies;
  doc["paired"] = json::array();
  for (const auto& d : s.paired)
    doc["paired"].push_back({{"a", d.a}, {"b", d.b}, {"metric", d.metric}, {"mean", d.mean}, {"se", d.se},
                             {"a_better", d.a_better}, {"n_tasks", d.n_tasks}});
  return doc;
}

}  // namespace hublab
