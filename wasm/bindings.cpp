// The Embind bindings: declarations over the core's front-end API (core/api,
// and scenario/'s presets, scenario source and browser limits), with no logic
// of their own. Two rules make the module safe to call from JS:
//   - no C++ exception escapes: every bound call runs inside `guarded`, which
//     turns any exception into a plain object {hublabError: "field: reason"}
//     (the CLI's message) that the JS wrapper (hublab.mjs) throws as an Error.
//     An escaped exception would reach JS as a bare number and leak its memory.
//   - JS values are checked here, not trusted: numbers arrive as `val` and must
//     be finite integers in range, strings must be strings.
// Bulk data leaves as typed arrays (copies: a view into wasm memory would
// detach when memory grows).
#include <emscripten/bind.h>
#include <emscripten/val.h>
#include <malloc.h>

#include <cmath>
#include <memory>
#include <new>
#include <string>

#include "api/catalog.h"
#include "api/episode_session.h"
#include "api/version.h"
#include "experiment/confidence.h"
#include "policy/policy_options.h"
#include "scenario/presets.h"
#include "scenario/scenario_source.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"

namespace {

using emscripten::val;
using hublab::ScenarioError;

template <class F>
val guarded(F&& body) {
  std::string message;
  try {
    return body();
  } catch (const std::bad_alloc&) {
    message = "memory: out of memory (the module's heap is at most 2 GiB): choose a smaller grid or fewer steps";
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
    message = "unknown error";
  }
  val error = val::object();
  error.set("hublabError", message);
  return error;
}

std::string string_arg(const val& v, const char* field) {
  if (!v.isString()) throw ScenarioError(field, "must be a string");
  return v.as<std::string>();
}

int int_arg(const val& v, const char* field, double min, double max) {
  if (!v.isNumber()) throw ScenarioError(field, "must be a number");
  const double x = v.as<double>();
  if (!std::isfinite(x) || x != std::floor(x)) throw ScenarioError(field, "must be an integer");
  if (x < min || x > max) throw ScenarioError(field, "must lie in [" + hublab::format_number(min) + ", " + hublab::format_number(max) + "]");
  return static_cast<int>(x);
}

template <class T>
val typed_array(const char* type, const std::vector<T>& v) {
  return val::global(type).new_(emscripten::typed_memory_view(v.size(), v.data()));
}

// A browser tab's limits (the session configuration's default too).
hublab::ValidationLimits browser_limits() {
  hublab::ValidationLimits limits;
  limits.memory_bytes = hublab::ValidationLimits::kBrowserMemoryBytes;
  return limits;
}

// The scenario of a catalog call: a preset name or scenario JSON text.
hublab::Scenario scenario_arg(const val& v) { return hublab::resolve_scenario(string_arg(v, "scenario"), browser_limits()); }

// One episode, owned by JS: free it with .delete() (the wrapper does).
class Session {
 public:
  val open(val config) {
    return guarded([&] {
      session_ = std::make_unique<hublab::EpisodeSession>(hublab::parse_session_config(string_arg(config, "config")));
      return val(true);
    });
  }
  val advance(val n) { return guarded([&] { return val(get().advance(int_arg(n, "steps", 0, hublab::ValidationLimits::kMaxSteps))); }); }
  val t() { return guarded([&] { return val(get().t()); }); }
  val steps() { return guarded([&] { return val(get().steps()); }); }
  val done() { return guarded([&] { return val(get().done()); }); }
  val seriesWidth(val name) { return guarded([&] { return val(get().series_width(string_arg(name, "series"))); }); }
  val series(val name, val from, val to) {
    return guarded([&] {
      const std::string n = string_arg(name, "series");
      const int a = int_arg(from, "from", 0, 2e9), b = int_arg(to, "to", 0, 2e9);
      if (hublab::EpisodeSession::is_integer_series(n)) return typed_array("Int32Array", get().integer_series(n, a, b));
      return typed_array("Float64Array", get().double_series(n, a, b));
    });
  }
  val info() { return guarded([&] { return val(get().info().dump()); }); }
  val insight(val t) { return guarded([&] { return val(get().insight(int_arg(t, "t", 0, 2e9)).dump()); }); }
  val events(val from, val to) {
    return guarded([&] { return val(get().events(int_arg(from, "from", 0, 2e9), int_arg(to, "to", 0, 2e9)).dump()); });
  }
  val step(val t) { return guarded([&] { return val(get().step_json(int_arg(t, "t", 0, 2e9)).dump()); }); }
  val trace(val format) { return guarded([&] { return val(get().trace_text(string_arg(format, "format"))); }); }
  val record() { return guarded([&] { return val(get().record().dump()); }); }

 private:
  hublab::EpisodeSession& get() {
    if (!session_) throw ScenarioError("session", "not open");
    return *session_;
  }
  std::unique_ptr<hublab::EpisodeSession> session_;
};

val presets() { return guarded([] { return val(hublab::presets_json().dump()); }); }
val presetJson(val name) { return guarded([&] { return val(hublab::preset_json(string_arg(name, "name"))); }); }
val checkScenario(val text, val memory_limit_mib) {
  return guarded([&] {
    hublab::ValidationLimits limits = browser_limits();
    if (!memory_limit_mib.isUndefined())
      limits.memory_bytes = static_cast<std::uint64_t>(int_arg(memory_limit_mib, "memory_limit_mib", 1, hublab::ValidationLimits::kMaxMemoryMiB)) << 20;
    return val(hublab::check_scenario_text(string_arg(text, "scenario"), limits).dump());
  });
}
val policies(val scenario) { return guarded([&] { return val(hublab::policies_json(scenario_arg(scenario)).dump()); }); }
val suites(val scenario) { return guarded([&] { return val(hublab::suites_json(scenario_arg(scenario)).dump()); }); }
val seriesNames() {
  return guarded([] {
    nlohmann::json names = hublab::EpisodeSession::series_names();
    return val(names.dump());
  });
}
val parseSpec(val text) { return guarded([&] { return val(hublab::parse_spec_json(string_arg(text, "spec")).dump()); }); }
val formatSpec(val spec) { return guarded([&] { return val(hublab::format_spec_json(string_arg(spec, "spec")).dump()); }); }
val seriesInfo() { return guarded([] { return val(hublab::series_json().dump()); }); }
// Per column of a rows x width table (a row-major Float64Array): the
// level-confidence Student-t interval of the column's mean, as
// {mean, lo, hi} Float64Arrays (experiment/confidence.h).
val columnIntervals(val values, val rows, val level) {
  return guarded([&] {
    if (!values.instanceof(val::global("Float64Array"))) throw ScenarioError("values", "must be a Float64Array");
    if (!level.isNumber()) throw ScenarioError("level", "must be a number");
    const int n = int_arg(rows, "rows", 1, 1e9);
    const std::vector<double> v = emscripten::convertJSArrayToNumberVector<double>(values);
    if (v.size() % n != 0) throw ScenarioError("values", "its length must be a multiple of rows");
    const auto intervals = hublab::column_intervals(v, n, v.size() / n, level.as<double>());
    std::vector<double> mean, lo, hi;
    for (const auto& c : intervals) mean.push_back(c.mean), lo.push_back(c.lo), hi.push_back(c.hi);
    val out = val::object();
    out.set("mean", typed_array("Float64Array", mean));
    out.set("lo", typed_array("Float64Array", lo));
    out.set("hi", typed_array("Float64Array", hi));
    return out;
  });
}
std::string version() { return hublab::kVersion; }

// Bytes the C++ heap has handed out and not taken back: for leak tests.
double heapBytesInUse() { return static_cast<double>(mallinfo().uordblks); }

}  // namespace

EMSCRIPTEN_BINDINGS(hublab) {
  emscripten::function("presets", &presets);
  emscripten::function("presetJson", &presetJson);
  emscripten::function("checkScenario", &checkScenario);
  emscripten::function("policies", &policies);
  emscripten::function("suites", &suites);
  emscripten::function("seriesNames", &seriesNames);
  emscripten::function("seriesInfo", &seriesInfo);
  emscripten::function("parseSpec", &parseSpec);
  emscripten::function("formatSpec", &formatSpec);
  emscripten::function("heapBytesInUse", &heapBytesInUse);
  emscripten::function("columnIntervals", &columnIntervals);
  emscripten::function("version", &version);
  emscripten::class_<Session>("Session")
      .constructor<>()
      .function("open", &Session::open)
      .function("advance", &Session::advance)
      .function("t", &Session::t)
      .function("steps", &Session::steps)
      .function("done", &Session::done)
      .function("seriesWidth", &Session::seriesWidth)
      .function("series", &Session::series)
      .function("info", &Session::info)
      .function("insight", &Session::insight)
      .function("events", &Session::events)
      .function("step", &Session::step)
      .function("trace", &Session::trace)
      .function("record", &Session::record);
}
