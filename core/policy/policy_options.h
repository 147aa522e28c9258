// Policy specifications as written on the command line: a name and options,
// "naive:T=50,teacher=2". Each policy reads its options with typed getters
// that check ranges, then calls finish() so that an unknown option is an error.
//
// The getters also describe what they read: every call records the option's
// key, type, default, range and help text in schema(). The registry reads a
// policy's options once with an empty specification to list them, so the
// CLI's help, the web page's form and the validation come from the same calls
// and cannot disagree.
#pragma once

#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace hublab {

struct PolicySpec {
  std::string name;
  std::map<std::string, std::string> options;
  std::vector<std::string> keys;  // the options' keys in the order written
  std::string text;               // the specification as written; it labels results
};

// The grammar of a specification, parsed and written here only (front ends
// in JS ask the core through the module's parseSpec and formatSpec):
//   spec   = name [ ":" option { "," option } ]
//   option = key "=" value        (key and value non-empty, neither holding "," or "=";
//                                  a key given once)
// Parses "name" or "name:key=value,key=value". Throws ScenarioError (field
// "policy") on an empty name, a malformed or repeated option.
PolicySpec parse_policy_spec(const std::string& text);
// The specification of `name` with `options` in the order given, options
// with an empty value left out: the inverse of parse_policy_spec. Throws
// ScenarioError ("policy NAME") for a name or key the grammar cannot hold.
std::string format_policy_spec(const std::string& name, const std::vector<std::pair<std::string, std::string>>& options);

// What kind of value an option takes (OptionSchema::type).
enum class OptionType { Int, Double, Bool, Choice, Teacher };
// "int", "double", "bool", "choice", "teacher".
const char* option_type_name(OptionType type);

// One option of a policy, as its getter read it.
struct OptionSchema {
  std::string key;
  OptionType type = OptionType::Int;
  // The value used when the option is absent, as the user would write it;
  // empty when the default is "none" (no time budget) or depends on the
  // scenario (naive's teacher: the one of median beta).
  std::string default_text;
  // Int and Double: the allowed range (an infinite bound means none).
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  // Choice: the allowed values; Teacher: the scenario's teacher names (an
  // index 1..M is accepted too); Bool: "0" and "1".
  std::vector<std::string> choices;
  std::string help;
};

class PolicyOptions {
 public:
  explicit PolicyOptions(const PolicySpec& spec) : spec_(spec) {}

  // Each getter returns the option's value, or `fallback` when it is absent,
  // and throws ScenarioError (field "policy NAME.KEY") when the text is
  // malformed or out of [min, max]. `help` says what the option does.
  int get_int(const std::string& key, int fallback, int min, int max, const std::string& help);
  double get_double(const std::string& key, double fallback, double min, double max, const std::string& help);
  std::string get_choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed,
                         const std::string& help);
  bool get_bool(const std::string& key, bool fallback, const std::string& help);
  // A teacher of `scenario` by name or 1-based index, as a 0-based index;
  // `fallback` (described by `fallback_help`) when absent.
  int get_teacher(const std::string& key, const Scenario& scenario, int fallback, const std::string& help);
  bool has(const std::string& key) const { return spec_.options.count(key) > 0; }
  // Throws if the specification has an option no getter asked for.
  void finish() const;
  // The field name for errors: "policy naive.T".
  std::string field(const std::string& key) const;
  // Every option read so far, in the order first read.
  const std::vector<OptionSchema>& schema() const { return schema_; }

 private:
  template <typename T, typename Parse>
  T get_number(OptionSchema entry, T fallback, T min, T max, const char* kind, Parse parse);
  // Marks the option read, records its schema (once) and returns its text, if present.
  const std::string* take(OptionSchema entry);

  const PolicySpec& spec_;
  std::set<std::string> used_;
  std::vector<OptionSchema> schema_;
};

// A number as a user would write it: the shortest text that reads back
// exactly ("0.5", "1e-06", "200000").
std::string format_number(double x);

}  // namespace hublab
