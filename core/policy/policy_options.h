// Policy specifications as written on the command line: a name and options,
// "naive:T=50,teacher=2". Each policy reads its options with typed getters
// that check ranges, then calls finish() so that an unknown option is an error.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace hublab {

struct PolicySpec {
  std::string name;
  std::map<std::string, std::string> options;
  std::string text;  // the specification as written; it labels results
};

// Parses "name" or "name:key=value,key=value". Throws ScenarioError (field
// "policy") on an empty name, a malformed or repeated option.
PolicySpec parse_policy_spec(const std::string& text);

class PolicyOptions {
 public:
  explicit PolicyOptions(const PolicySpec& spec) : spec_(spec) {}

  int get_int(const std::string& key, int fallback, int min, int max);
  double get_double(const std::string& key, double fallback, double min, double max);
  std::string get_choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);
  bool get_bool(const std::string& key, bool fallback);
  // The raw text of an option, or `fallback` if absent.
  std::string get_text(const std::string& key, const std::string& fallback);
  bool has(const std::string& key) const { return spec_.options.count(key) > 0; }
  // Throws if the specification has an option no getter asked for.
  void finish() const;
  // The field name for errors: "policy naive.T".
  std::string field(const std::string& key) const;

 private:
  template <typename T, typename Parse>
  T get_number(const std::string& key, T fallback, T min, T max, const char* kind, Parse parse);

  const PolicySpec& spec_;
  std::set<std::string> used_;
};

}  // namespace hublab
