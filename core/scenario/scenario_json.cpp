#include "scenario/scenario_json.h"

#include <algorithm>
#include <set>

#include "scenario/scenario_error.h"
#include "scenario/strict_json.h"
#include "scenario/validate.h"

namespace hublab {
namespace {

using nlohmann::json;

std::string at(const std::string& field, std::size_t index) { return field + "[" + std::to_string(index) + "]"; }

// Rejects keys the format does not define: a typo must not be silently ignored.
void require_keys(const json& obj, const std::string& field, std::initializer_list<const char*> allowed) {
  if (!obj.is_object()) throw ScenarioError(field.empty() ? "(document)" : field, "must be a JSON object");
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string& key = it.key();  // not a structured binding: clang 14 cannot capture those
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      throw ScenarioError(field.empty() ? key : field + "." + key, "unknown key (allowed: " + list + ")");
    }
  }
}

double number(const json& v, const std::string& field) {
  if (!v.is_number()) throw ScenarioError(field, "must be a number");
  return v.get<double>();
}

int integer(const json& v, const std::string& field) {
  if (!v.is_number_integer()) throw ScenarioError(field, "must be an integer");
  const auto x = v.get<std::int64_t>();
  if (x < INT32_MIN || x > INT32_MAX) throw ScenarioError(field, "integer out of range");
  return static_cast<int>(x);
}

std::string string(const json& v, const std::string& field) {
  if (!v.is_string()) throw ScenarioError(field, "must be a string");
  return v.get<std::string>();
}

const json& array(const json& v, const std::string& field) {
  if (!v.is_array()) throw ScenarioError(field, "must be an array");
  return v;
}

std::vector<double> numbers(const json& v, const std::string& field) {
  std::vector<double> out;
  for (std::size_t i = 0; i < array(v, field).size(); ++i) out.push_back(number(v[i], at(field, i)));
  return out;
}

std::vector<std::vector<double>> number_rows(const json& v, const std::string& field) {
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < array(v, field).size(); ++i) out.push_back(numbers(v[i], at(field, i)));
  return out;
}

std::vector<std::string> names(const json& v, const std::string& field) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < array(v, field).size(); ++i) out.push_back(string(v[i], at(field, i)));
  return out;
}

// An item named by its name or its 0-based index.
int item_ref(const json& v, const std::vector<std::string>& items, const std::string& field) {
  if (v.is_number_integer()) {
    const int i = integer(v, field);
    if (i < 0 || i >= static_cast<int>(items.size())) throw ScenarioError(field, "item index out of range");
    return i;
  }
  const std::string name = string(v, field);
  const auto it = std::find(items.begin(), items.end(), name);
  if (it == items.end()) throw ScenarioError(field, "unknown item \"" + name + "\"");
  return static_cast<int>(it - items.begin());
}

Task task_from_json(const json& v, const std::string& field, std::string default_name) {
  require_keys(v, field, {"name", "utility", "arms"});
  Task t;
  t.name = v.contains("name") ? string(v["name"], field + ".name") : std::move(default_name);
  if (!v.contains("utility")) throw ScenarioError(field + ".utility", "is required");
  if (!v.contains("arms")) throw ScenarioError(field + ".arms", "is required");
  t.utility = numbers(v["utility"], field + ".utility");
  t.arms = number_rows(v["arms"], field + ".arms");
  return t;
}

void read_grid(const json& g, Scenario& sc, const ValidationLimits& limits) {
  require_keys(g, "grid", {"utility_levels", "arm_resolution", "arm_distributions"});
  if (!g.contains("utility_levels")) throw ScenarioError("grid.utility_levels", "is required");
  const json& ul = array(g["utility_levels"], "grid.utility_levels");
  // One list shared by every item, or one list per item.
  if (!ul.empty() && ul[0].is_array()) sc.utility_levels = number_rows(ul, "grid.utility_levels");
  else sc.utility_levels.assign(sc.items.size(), numbers(ul, "grid.utility_levels"));

  const bool has_res = g.contains("arm_resolution");
  const bool has_list = g.contains("arm_distributions");
  if (has_res == has_list) throw ScenarioError("grid", "give exactly one of arm_resolution and arm_distributions");
  if (has_res) {
    sc.arm_resolution = integer(g["arm_resolution"], "grid.arm_resolution");
    if (sc.arm_resolution < 1) throw ScenarioError("grid.arm_resolution", "must be at least 1");
    const double size = simplex_grid_size(sc.num_items(), sc.arm_resolution);
    if (size > 1e7) throw ScenarioError("grid.arm_resolution", "more than 10^7 candidate distributions per arm");
    // Sized from the counts before the grid is built: a grid too large is
    // rejected at once, not after seconds and gigabytes of building it.
    check_belief_memory(belief_memory_bytes(utility_vector_count(sc.utility_levels), size, static_cast<double>(sc.items.size()), static_cast<double>(sc.arms.size())), limits);
    sc.arm_distributions = simplex_grid(sc.num_items(), sc.arm_resolution);
  } else {
    sc.arm_resolution = 0;
    sc.arm_distributions = number_rows(g["arm_distributions"], "grid.arm_distributions");
  }
}

void read_prior(const json& p, Scenario& sc) {
  require_keys(p, "prior", {"utility", "arms", "betas"});
  // "uniform" or a list of weight lists.
  auto weights = [&](const char* key) -> std::vector<std::vector<double>> {
    const std::string f = std::string("prior.") + key;
    if (!p.contains(key)) return {};
    if (p[key].is_string()) {
      if (p[key] != "uniform") throw ScenarioError(f, "must be \"uniform\" or a list of weight lists");
      return {};
    }
    return number_rows(p[key], f);
  };
  sc.prior.utility = weights("utility");
  sc.prior.arms = weights("arms");
  if (p.contains("betas")) {
    const json& b = p["betas"];
    if (b == "independent") sc.prior.betas = BetaProfiles::Independent;
    else if (b == "distinct") sc.prior.betas = BetaProfiles::Distinct;
    else throw ScenarioError("prior.betas", "must be \"independent\" or \"distinct\" (no two teachers share a beta)");
  }
}

void read_query_profile(const json& q, Scenario& sc, const ValidationLimits& limits) {
  if (q.is_string()) {
    if (q != "uniform") throw ScenarioError("query_profile", "must be \"uniform\" or a list of pairs");
    const double n = static_cast<double>(sc.num_items());
    check_query_profile_memory(n * (n - 1.0), limits);  // before the N(N-1) pairs are made
    sc.query_profile = uniform_query_profile(sc.num_items());
    return;
  }
  for (std::size_t k = 0; k < array(q, "query_profile").size(); ++k) {
    const std::string f = at("query_profile", k);
    require_keys(q[k], f, {"pair", "weight"});
    if (!q[k].contains("pair")) throw ScenarioError(f + ".pair", "is required");
    const json& pair = array(q[k]["pair"], f + ".pair");
    if (pair.size() != 2) throw ScenarioError(f + ".pair", "must name exactly two items");
    QueryPair qp;
    qp.first = item_ref(pair[0], sc.items, f + ".pair[0]");
    qp.second = item_ref(pair[1], sc.items, f + ".pair[1]");
    qp.weight = q[k].contains("weight") ? number(q[k]["weight"], f + ".weight") : 1.0;
    sc.query_profile.push_back(qp);
  }
}

}  // namespace

Scenario scenario_from_json(const json& doc, const ValidationLimits& limits) {
  require_keys(doc, "", {"name", "description", "items", "arms", "teachers", "discount", "steps", "query_profile",
                         "query_choice", "grid", "prior", "truth", "tasks"});
  Scenario sc;
  if (doc.contains("name")) sc.name = string(doc["name"], "name");
  if (doc.contains("description")) sc.description = string(doc["description"], "description");
  for (const char* key : {"items", "arms", "teachers", "grid"})
    if (!doc.contains(key)) throw ScenarioError(key, "is required");
  sc.items = names(doc["items"], "items");
  sc.arms = names(doc["arms"], "arms");
  const json& teachers = array(doc["teachers"], "teachers");
  for (std::size_t m = 0; m < teachers.size(); ++m) {
    const std::string f = at("teachers", m);
    require_keys(teachers[m], f, {"name", "beta", "cost", "beta_candidates", "beta_prior"});
    if (!teachers[m].contains("beta")) throw ScenarioError(f + ".beta", "is required");
    Teacher t;
    t.name = teachers[m].contains("name") ? string(teachers[m]["name"], f + ".name") : "teacher " + std::to_string(m + 1);
    t.beta = number(teachers[m]["beta"], f + ".beta");
    t.cost = teachers[m].contains("cost") ? number(teachers[m]["cost"], f + ".cost") : 0.0;
    if (teachers[m].contains("beta_candidates")) {
      t.beta_candidates = numbers(teachers[m]["beta_candidates"], f + ".beta_candidates");
      // Present but empty would read as "known": say so instead of silently trusting `beta`.
      if (t.beta_candidates.empty()) throw ScenarioError(f + ".beta_candidates", "needs at least 2 values (a known beta is given as beta alone)");
    }
    if (teachers[m].contains("beta_prior")) {
      if (!teachers[m].contains("beta_candidates")) throw ScenarioError(f + ".beta_prior", "needs beta_candidates (a prior over which values?)");
      const json& prior = teachers[m]["beta_prior"];
      if (!(prior.is_string() && prior.get<std::string>() == "uniform")) t.beta_prior = numbers(prior, f + ".beta_prior");
    }
    sc.teachers.push_back(t);
  }
  if (doc.contains("discount")) sc.discount = number(doc["discount"], "discount");
  if (doc.contains("steps")) sc.steps = integer(doc["steps"], "steps");
  if (sc.items.size() < 2) throw ScenarioError("items", "needs at least 2 entries");
  read_query_profile(doc.contains("query_profile") ? doc["query_profile"] : json("uniform"), sc, limits);
  if (doc.contains("query_choice")) {
    const std::string choice = string(doc["query_choice"], "query_choice");
    if (choice != "profile" && choice != "agent") throw ScenarioError("query_choice", "\"" + choice + "\" is not one of: profile, agent");
    sc.query_choice = choice == "agent" ? QueryChoice::Agent : QueryChoice::Profile;
  }
  read_grid(doc["grid"], sc, limits);
  if (doc.contains("prior")) read_prior(doc["prior"], sc);
  if (doc.contains("truth") && doc.contains("tasks")) throw ScenarioError("truth", "give either truth or tasks, not both");
  if (doc.contains("truth")) sc.tasks.push_back(task_from_json(doc["truth"], "truth", "truth"));
  if (doc.contains("tasks")) {
    const json& tasks = array(doc["tasks"], "tasks");
    for (std::size_t t = 0; t < tasks.size(); ++t)
      sc.tasks.push_back(task_from_json(tasks[t], at("tasks", t), "task " + std::to_string(t + 1)));
  }
  try {
    validate_scenario(sc, limits);
  } catch (const ScenarioError& e) {
    // The single "truth" is stored as task 0: report it under its own name.
    const std::string prefix = "tasks[0]";
    if (doc.contains("truth") && e.field().rfind(prefix, 0) == 0)
      throw ScenarioError("truth" + e.field().substr(prefix.size()), e.reason());
    throw;
  }
  return sc;
}

Scenario parse_scenario(const std::string& text, const ValidationLimits& limits) {
  return scenario_from_json(parse_strict_json(text, "", "(document)"), limits);
}

json scenario_to_json(const Scenario& sc) {
  json doc;
  doc["name"] = sc.name;
  if (!sc.description.empty()) doc["description"] = sc.description;
  doc["items"] = sc.items;
  doc["arms"] = sc.arms;
  doc["teachers"] = json::array();
  for (const auto& t : sc.teachers) {
    json teacher = {{"name", t.name}, {"beta", t.beta}, {"cost", t.cost}};
    if (t.beta_unknown()) {
      teacher["beta_candidates"] = t.beta_candidates;
      teacher["beta_prior"] = t.beta_prior.empty() ? json("uniform") : json(t.beta_prior);
    }
    doc["teachers"].push_back(std::move(teacher));
  }
  doc["discount"] = sc.discount;
  doc["steps"] = sc.steps;
  doc["query_profile"] = json::array();
  for (const auto& q : sc.query_profile)
    doc["query_profile"].push_back({{"pair", {sc.items[static_cast<std::size_t>(q.first)], sc.items[static_cast<std::size_t>(q.second)]}}, {"weight", q.weight}});
  // Written only when not the default, so that results files of earlier builds still resume.
  if (sc.query_choice == QueryChoice::Agent) doc["query_choice"] = "agent";
  json grid;
  grid["utility_levels"] = sc.utility_levels;
  if (sc.arm_resolution > 0) grid["arm_resolution"] = sc.arm_resolution;
  else grid["arm_distributions"] = sc.arm_distributions;
  doc["grid"] = grid;
  json prior;
  prior["utility"] = sc.prior.utility.empty() ? json("uniform") : json(sc.prior.utility);
  prior["arms"] = sc.prior.arms.empty() ? json("uniform") : json(sc.prior.arms);
  if (sc.prior.betas == BetaProfiles::Distinct) prior["betas"] = "distinct";  // only when not the default, as query_choice
  doc["prior"] = prior;
  doc["tasks"] = json::array();
  for (const auto& t : sc.tasks) doc["tasks"].push_back({{"name", t.name}, {"utility", t.utility}, {"arms", t.arms}});
  return doc;
}

}  // namespace hublab
