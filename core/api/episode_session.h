// An episode as a front end drives it: opened from a configuration (see
// session_config.h), stepped n at a time, and read back as named series, one
// row per time t = 0..t() (row 0 is the start: the prior, no action), so that
// a page can plot, scrub to any step and export without recomputing.
//
// It owns everything (scenario, model, world, belief, policy, history): no
// reference it hands out depends on an object the caller could free first.
// The history is kept as flat columns, one per series of
// experiment/series.h (a few dozen numbers per step for a small HUB), and the
// policy's insight for the last kKeptInsights steps only, so a long episode's
// memory grows by little more than its series. The series, their widths and
// meanings are the table's; info() lists them.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "api/session_config.h"
#include "experiment/episode.h"
#include "experiment/series.h"

namespace hublab {

class EpisodeSession {
 public:
  // Opens the episode (open_episode). Throws ScenarioError naming the field on any bad input.
  explicit EpisodeSession(const EpisodeRequest& request);
  // The front end's threads for each step's belief summary (belief/parallel_for.h: the same numbers).
  void set_parallel(ParallelFor parallel);

  // Takes up to `n` more steps (fewer at the end); returns how many it took.
  int advance(int n);
  bool done() const { return episode_->done(); }
  int t() const { return episode_->t(); }
  int steps() const { return episode_->steps(); }

  // Every series name, in the table's order; whether a name is an integer series; its width.
  static const std::vector<std::string>& series_names();
  static bool is_integer_series(const std::string& name);
  int series_width(const std::string& name) const;
  // Rows [from, to) of a series, flattened row-major (to is clamped to t() + 1).
  // Throws ScenarioError (field "series") for an unknown name, the wrong type or a bad range.
  std::vector<double> double_series(const std::string& name, int from, int to) const;
  std::vector<int> integer_series(const std::string& name, int from, int to) const;

  // The episode's facts as JSON: scenario (as the file format), task, policy,
  // action names, the truth (utilities, arm distributions, arm values, best arm, betas), the
  // steps, and the series [{name, type, shape, width, meaning, in_trace}].
  nlohmann::ordered_json info() const;
  // What the policy thought before the action of step t (1 <= t <= t(), and
  // among the last kKeptInsights steps).
  nlohmann::ordered_json insight(int t) const;
  // Steps [from, to) (1-based, to clamped to t() + 1) in words, for logs:
  // [{"t", "action", "action_name", "observation", "reward"}].
  nlohmann::ordered_json events(int from, int to) const;
  // Step t (1 <= t <= t()) as `hublab run -f jsonl` writes it.
  nlohmann::ordered_json step_json(int t) const;
  // The whole trace so far as `hublab run` writes it: CSV or JSON lines.
  std::string trace_text(const std::string& format) const;
  // The record so far, as an experiment's results file stores it.
  nlohmann::json record() const;

  const Episode& episode() const { return *episode_; }

  static constexpr int kKeptInsights = 10'000;

 private:
  // A series' rows t = 0..t(): integers or doubles, width numbers each.
  struct Column {
    std::vector<int> integers;
    std::vector<double> reals;
  };
  void check_step(int t, const char* what) const;
  void remember(const StepTrace* step);  // appends the row of the current t (null: the start)
  std::vector<double> row_at(int t) const;
  template <class T>
  std::vector<T> rows(const std::vector<T>& data, std::size_t series, int from, int to) const;

  std::shared_ptr<const HubModel> model_;
  std::unique_ptr<Episode> episode_;
  std::unique_ptr<SeriesLayout> layout_;  // over *model_
  std::vector<Column> columns_;           // one per series, in the table's order
  std::vector<double> row_;               // scratch: the row being appended
  std::vector<PolicyInsight> insights_;  // ring of the last kKeptInsights decisions, by t % kKeptInsights
};

}  // namespace hublab
