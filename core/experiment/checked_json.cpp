#include "experiment/checked_json.h"

#include <cmath>

#include "scenario/scenario_error.h"

namespace hublab::checked {

const nlohmann::json& member(const nlohmann::json& d, const std::string& where, const char* key) {
  if (!d.is_object()) throw ScenarioError(where, "must be a JSON object");
  const auto it = d.find(key);
  if (it == d.end()) throw ScenarioError(where + "." + key, "is required");
  return *it;
}

std::int64_t integer_in(const nlohmann::json& v, const std::string& field, std::int64_t lo, std::int64_t hi) {
  if (!v.is_number_integer()) throw ScenarioError(field, "must be an integer");
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) throw ScenarioError(field, "out of range");
  const auto x = v.get<std::int64_t>();
  if (x < lo || x > hi) throw ScenarioError(field, "out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

double finite_number(const nlohmann::json& v, const std::string& field) {
  if (!v.is_number()) throw ScenarioError(field, "must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw ScenarioError(field, "must be finite");
  return x;
}

std::string text(const nlohmann::json& v, const std::string& field) {
  if (!v.is_string()) throw ScenarioError(field, "must be a string");
  return v.get<std::string>();
}

std::vector<double> numbers(const nlohmann::json& v, const std::string& field) {
  if (!v.is_array()) throw ScenarioError(field, "must be an array");
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(finite_number(v[i], field + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace hublab::checked
