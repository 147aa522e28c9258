#include "registry/policy_registry.h"

#include "scenario/presets.h"
#include "scenario/scenario_error.h"

namespace hublab {

// Each policy's entry, defined in the policy's file.
#define HUBLAB_POLICY(entry) PolicyEntry entry();
#include "registry/policy_list.inc"
#undef HUBLAB_POLICY

namespace {

// The registrations, in menu order (registry/policy_list.inc).
const std::vector<PolicyEntry>& entries() {
  static const std::vector<PolicyEntry> all = {
#define HUBLAB_POLICY(entry) entry(),
#include "registry/policy_list.inc"
#undef HUBLAB_POLICY
  };
  return all;
}

const PolicyEntry* find_entry(const std::string& name) {
  for (const auto& e : entries())
    if (e.name == name) return &e;
  return nullptr;
}

}  // namespace

std::vector<PolicyInfo> list_policies(const Scenario& scenario) {
  std::vector<PolicyInfo> out;
  for (const auto& e : entries()) {
    const PolicySpec none{e.name, {}, {}, e.name};
    PolicyOptions opts(none);
    const PolicyRecipe recipe = e.configure(opts, scenario);
    out.push_back({e.name, e.summary, recipe.reads_truth, opts.schema()});
  }
  return out;
}

std::vector<PolicyInfo> list_policies() {
  // Any valid scenario whose median-beta teacher can serve naive describes the options.
  static const Scenario fruit = load_preset("fruit");
  return list_policies(fruit);
}

std::string options_help(const PolicyInfo& info) {
  std::string out;
  for (const auto& o : info.options) {
    out += o.key + "=" + (o.default_text.empty() ? "<none>" : o.default_text) + " (" + option_type_name(o.type);
    if (o.type == OptionType::Int || o.type == OptionType::Double)
      out += " in [" + format_number(o.min) + ", " + format_number(o.max) + "]";
    if (o.type == OptionType::Choice) {
      std::string list;
      for (const auto& c : o.choices) list += (list.empty() ? "" : "|") + c;
      out += ": " + list;
    }
    out += "): " + o.help + "\n";
  }
  return out;
}

PolicyFactory::PolicyFactory(const PolicySpec& spec, const Scenario& sc) : spec_(spec) {
  const PolicyEntry* entry = find_entry(spec_.name);
  if (!entry) {
    std::string names;
    for (const auto& e : entries()) names += (names.empty() ? "" : ", ") + e.name;
    throw ScenarioError("policy", "unknown policy \"" + spec_.name + "\" (known: " + names + ")");
  }
  PolicyOptions opts(spec_);
  recipe_ = entry->configure(opts, sc);
  opts.finish();
}

}  // namespace hublab
