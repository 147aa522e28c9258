#include "policy/policy_options.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "scenario/scenario_error.h"

namespace hublab {

PolicySpec parse_policy_spec(const std::string& text) {
  PolicySpec spec;
  spec.text = text;
  const auto colon = text.find(':');
  spec.name = text.substr(0, colon);
  if (spec.name.empty()) throw ScenarioError("policy", "empty policy name in \"" + text + "\"");
  if (spec.name.find_first_of(",=") != std::string::npos) throw ScenarioError("policy", "\"" + spec.name + "\" is not a policy name (it holds ',' or '=')");
  if (colon == std::string::npos) return spec;
  std::string rest = text.substr(colon + 1);
  std::size_t start = 0;
  while (start <= rest.size()) {
    const auto comma = rest.find(',', start);
    const std::string item = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size() || item.find('=', eq + 1) != std::string::npos)
      throw ScenarioError("policy " + spec.name, "option \"" + item + "\" is not of the form key=value");
    if (!spec.options.emplace(item.substr(0, eq), item.substr(eq + 1)).second)
      throw ScenarioError("policy " + spec.name, "option \"" + item.substr(0, eq) + "\" given twice");
    spec.keys.push_back(item.substr(0, eq));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return spec;
}

std::string format_policy_spec(const std::string& name, const std::vector<std::pair<std::string, std::string>>& options) {
  if (name.empty() || name.find_first_of(":,=") != std::string::npos)
    throw ScenarioError("policy", "\"" + name + "\" is not a policy name (empty, or holding ':', ',' or '=')");
  std::string text = name;
  char separator = ':';
  for (const auto& [key, value] : options) {
    if (value.empty()) continue;
    if (key.empty() || key.find_first_of(":,=") != std::string::npos || value.find_first_of(",=") != std::string::npos)
      throw ScenarioError("policy " + name, "option \"" + key + "=" + value + "\" cannot be written: keys and values hold no ',' or '='");
    text += separator;
    text += key + "=" + value;
    separator = ',';
  }
  parse_policy_spec(text);  // a key given twice
  return text;
}

const char* option_type_name(OptionType type) {
  switch (type) {
    case OptionType::Int: return "int";
    case OptionType::Double: return "double";
    case OptionType::Bool: return "bool";
    case OptionType::Choice: return "choice";
    case OptionType::Teacher: return "teacher";
  }
  return "?";
}

std::string format_number(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  if (x == std::floor(x) && std::abs(x) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", x);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

namespace {

// A schema entry without a numeric range.
OptionSchema unranged(const std::string& key, OptionType type, std::string fallback, std::vector<std::string> choices,
                      const std::string& help) {
  OptionSchema o;
  o.key = key;
  o.type = type;
  o.default_text = std::move(fallback);
  o.choices = std::move(choices);
  o.help = help;
  return o;
}

}  // namespace

std::string PolicyOptions::field(const std::string& key) const { return "policy " + spec_.name + "." + key; }

const std::string* PolicyOptions::take(OptionSchema entry) {
  if (used_.insert(entry.key).second) schema_.push_back(entry);
  const auto it = spec_.options.find(entry.key);
  return it == spec_.options.end() ? nullptr : &it->second;
}

// The option's value parsed by `parse` (which returns false on malformed
// text) and checked against [min, max], or the fallback when it is absent.
template <typename T, typename Parse>
T PolicyOptions::get_number(OptionSchema entry, T fallback, T min, T max, const char* kind, Parse parse) {
  entry.min = static_cast<double>(min);
  entry.max = static_cast<double>(max);
  entry.default_text = std::isfinite(static_cast<double>(fallback)) ? format_number(static_cast<double>(fallback)) : "";
  const std::string key = entry.key;
  const std::string* text = take(std::move(entry));
  if (!text) return fallback;
  T x{};
  if (!parse(*text, x)) throw ScenarioError(field(key), "\"" + *text + "\" is not " + kind);
  if (x < min || x > max)
    throw ScenarioError(field(key), "must lie in [" + format_number(static_cast<double>(min)) + ", " +
                                        format_number(static_cast<double>(max)) + "]");
  return x;
}

double PolicyOptions::get_double(const std::string& key, double fallback, double min, double max, const std::string& help) {
  return get_number<double>(unranged(key, OptionType::Double, "", {}, help), fallback, min, max, "a finite number",
                            [](const std::string& t, double& x) {
                              char* end = nullptr;
                              x = std::strtod(t.c_str(), &end);
                              return end != t.c_str() && *end == '\0' && std::isfinite(x);
                            });
}

int PolicyOptions::get_int(const std::string& key, int fallback, int min, int max, const std::string& help) {
  return get_number<int>(unranged(key, OptionType::Int, "", {}, help), fallback, min, max, "an integer",
                         [](const std::string& t, int& x) {
                           char* end = nullptr;
                           const long v = std::strtol(t.c_str(), &end, 10);
                           x = static_cast<int>(std::clamp<long>(v, INT32_MIN, INT32_MAX));
                           return end != t.c_str() && *end == '\0';
                         });
}

std::string PolicyOptions::get_choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed,
                                      const std::string& help) {
  const std::string* text = take(unranged(key, OptionType::Choice, fallback, allowed, help));
  const std::string v = text ? *text : fallback;
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw ScenarioError(field(key), "\"" + v + "\" is not one of: " + list);
}

bool PolicyOptions::get_bool(const std::string& key, bool fallback, const std::string& help) {
  const std::string* text = take(unranged(key, OptionType::Bool, fallback ? "1" : "0", {"0", "1"}, help));
  if (!text) return fallback;
  if (*text == "1" || *text == "true") return true;
  if (*text == "0" || *text == "false") return false;
  throw ScenarioError(field(key), "\"" + *text + "\" is not one of: 0, 1, false, true");
}

int PolicyOptions::get_teacher(const std::string& key, const Scenario& sc, int fallback, const std::string& help) {
  std::vector<std::string> names;
  for (const auto& t : sc.teachers) names.push_back(t.name);
  const std::string* text = take(unranged(key, OptionType::Teacher, "", names, help));
  if (!text) return fallback;
  for (int m = 0; m < sc.num_teachers(); ++m)
    if (sc.teachers[static_cast<std::size_t>(m)].name == *text) return m;
  const bool digits = !text->empty() && std::all_of(text->begin(), text->end(), [](char c) { return c >= '0' && c <= '9'; });
  if (digits && text->size() < 9) {
    const int m = std::stoi(*text);
    if (m >= 1 && m <= sc.num_teachers()) return m - 1;
  }
  throw ScenarioError(field(key), "\"" + *text + "\" is neither a teacher name nor an index in [1, " +
                                      std::to_string(sc.num_teachers()) + "]");
}

void PolicyOptions::finish() const {
  for (const auto& [key, value] : spec_.options)
    if (!used_.count(key)) {
      std::string list;
      for (const auto& u : schema_) list += (list.empty() ? "" : ", ") + u.key;
      throw ScenarioError(field(key), "unknown option" + (list.empty() ? std::string(" (this policy takes none)") : " (allowed: " + list + ")"));
    }
}

}  // namespace hublab
