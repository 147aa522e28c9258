#include "policy/policy_options.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "scenario/scenario_error.h"

namespace hublab {

PolicySpec parse_policy_spec(const std::string& text) {
  PolicySpec spec;
  spec.text = text;
  const auto colon = text.find(':');
  spec.name = text.substr(0, colon);
  if (spec.name.empty()) throw ScenarioError("policy", "empty policy name in \"" + text + "\"");
  if (colon == std::string::npos) return spec;
  std::string rest = text.substr(colon + 1);
  std::size_t start = 0;
  while (start <= rest.size()) {
    const auto comma = rest.find(',', start);
    const std::string item = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw ScenarioError("policy " + spec.name, "option \"" + item + "\" is not of the form key=value");
    if (!spec.options.emplace(item.substr(0, eq), item.substr(eq + 1)).second)
      throw ScenarioError("policy " + spec.name, "option \"" + item.substr(0, eq) + "\" given twice");
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return spec;
}

std::string PolicyOptions::field(const std::string& key) const { return "policy " + spec_.name + "." + key; }

std::string PolicyOptions::get_text(const std::string& key, const std::string& fallback) {
  used_.insert(key);
  const auto it = spec_.options.find(key);
  return it == spec_.options.end() ? fallback : it->second;
}

// The option's value parsed by `parse` (which returns false on malformed
// text) and checked against [min, max], or the fallback when it is absent.
template <typename T, typename Parse>
T PolicyOptions::get_number(const std::string& key, T fallback, T min, T max, const char* kind, Parse parse) {
  const bool present = has(key);
  const std::string text = get_text(key, "");
  if (!present) return fallback;
  T x{};
  if (!parse(text, x)) throw ScenarioError(field(key), "\"" + text + "\" is not " + kind);
  if (x < min || x > max)
    throw ScenarioError(field(key), "must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return x;
}

double PolicyOptions::get_double(const std::string& key, double fallback, double min, double max) {
  return get_number<double>(key, fallback, min, max, "a finite number", [](const std::string& t, double& x) {
    char* end = nullptr;
    x = std::strtod(t.c_str(), &end);
    return end != t.c_str() && *end == '\0' && std::isfinite(x);
  });
}

int PolicyOptions::get_int(const std::string& key, int fallback, int min, int max) {
  return get_number<int>(key, fallback, min, max, "an integer", [](const std::string& t, int& x) {
    char* end = nullptr;
    const long v = std::strtol(t.c_str(), &end, 10);
    x = static_cast<int>(std::clamp<long>(v, INT32_MIN, INT32_MAX));
    return end != t.c_str() && *end == '\0';
  });
}

std::string PolicyOptions::get_choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
  const std::string v = get_text(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw ScenarioError(field(key), "\"" + v + "\" is not one of: " + list);
}

bool PolicyOptions::get_bool(const std::string& key, bool fallback) {
  const std::string v = get_choice(key, fallback ? "1" : "0", {"0", "1", "false", "true"});
  return v == "1" || v == "true";
}

void PolicyOptions::finish() const {
  for (const auto& [key, value] : spec_.options)
    if (!used_.count(key)) {
      std::string list;
      for (const auto& u : used_) list += (list.empty() ? "" : ", ") + u;
      throw ScenarioError(field(key), "unknown option" + (list.empty() ? std::string(" (this policy takes none)") : " (allowed: " + list + ")"));
    }
}

}  // namespace hublab
