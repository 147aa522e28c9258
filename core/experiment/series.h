// Every per-step series of an episode, declared once.
//
// A series is a named quantity with one row per time t = 0..T (row 0 is the
// start: the prior, before any action), each row `width` numbers, the width
// following from the model (one per item, per arm, ...). This table is the one
// place that says which series exist, what they hold and how a step computes
// them. Everything else is derived from it:
//   - EpisodeSession's columns (api/episode_session.h) and the wasm module's
//     series(), seriesNames(), seriesWidth() and seriesInfo();
//   - the traces of `hublab run` (experiment/trace.h): every series marked
//     `in_trace`, in table order, in both JSON lines and CSV;
//   - the typings of the JS API (generated from seriesInfo() at build time,
//     wasm/write-series-types.mjs) and the explorer's episode store.
// Adding a series is one row below and the code that computes it.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "belief/belief_summary.h"
#include "experiment/episode.h"

namespace hublab {

enum class SeriesType { Integer, Real };

// What a row's numbers are indexed by; the width follows from the model.
enum class SeriesShape {
  Scalar,        // one number
  PerItem,       // one per item
  PerItemLevel,  // one per (item, level), item-major: the sum of the items' level counts
  PerArm,        // one per arm
  PerTeacher,    // one per teacher
};

// When a trace step shows a series that is in the trace.
enum class TraceWhen {
  Always,
  OnPull,   // only steps that pulled an arm (JSON: the key is left out on queries; CSV: empty cells)
  OnQuery,  // only steps that asked a teacher
};

// What one row is computed from: the episode after its step t, that step (null
// at t = 0), and the summary of the belief and the policy's insight, computed
// once per row for every series.
struct StepView {
  const Episode& episode;
  const StepTrace* step;
  const BeliefSummary& belief;
  const PolicyInsight& insight;
};

struct SeriesSpec {
  const char* name;
  SeriesType type;
  SeriesShape shape;
  // One line: what the number is (docs, the typings, tooltips).
  const char* meaning;
  bool in_trace;
  TraceWhen when;
  // Nested under this key in a JSON trace step (the query's pair, label and
  // teacher: "query"); nullptr: at the top level.
  const char* trace_group;
  // Appends the row's `width` numbers (integers as exact doubles) to `out`.
  void (*fill)(const StepView& view, std::vector<double>& out);
};

// The table, in the order of traces and listings.
const std::vector<SeriesSpec>& series_table();
// The series called `name`, or nullptr.
const SeriesSpec* find_series(std::string_view name);
// "integer" or "real"; "scalar", "item", "item_level", "arm", "teacher".
const char* series_type_name(SeriesType type);
const char* series_shape_name(SeriesShape shape);

// Where each series sits in one row of all of them, for one model.
// The most work one step's row may take (ProductBelief::best_arm_probabilities_work, counted on the
// layout's ValueOrder when it keeps one), about half a second natively.
inline constexpr double kMaxSeriesStepWork = 1e9;

class SeriesLayout {
 public:
  // Throws ScenarioError("arms", ...) when a row's best-arm probabilities would take more than kMaxSeriesStepWork.
  explicit SeriesLayout(const HubModel& model);
  // The most memory a layout keeps (its ValueOrder), before the model is built.
  static double memory_bytes(const GridCounts& grid) { return ValueOrder::kept_bytes(grid, ValueOrder::kDefaultBudgetBytes); }

  std::size_t size() const { return offsets_.size(); }  // = series_table().size()
  int width(std::size_t series) const { return widths_[series]; }
  std::size_t offset(std::size_t series) const { return offsets_[series]; }
  std::size_t row_width() const { return row_width_; }
  // The index of series `name` in the table; throws ScenarioError (field
  // "series") naming the known ones when there is none.
  std::size_t index(std::string_view name) const;
  // A name for element j of a series: the item, arm or teacher, or "item=level".
  std::string element_name(std::size_t series, int j) const;
  const HubModel& model() const { return model_; }
  // The grid's value order, which the rows' best-arm probabilities sweep (null
  // when it would take more than ValueOrder::kDefaultBudgetBytes: sorted each row).
  const ValueOrder* value_order() const { return value_order_.get(); }
  // The front end's threads for each row's best-arm sweep (belief/parallel_for.h: the same numbers with or
  // without); empty by default.
  void set_parallel(ParallelFor parallel) { parallel_ = std::move(parallel); }
  const ParallelFor& parallel() const { return parallel_; }

  // The row of every series after the episode's last step (`step`, null at
  // t = 0): row_width() numbers, each series at its offset.
  void fill(const Episode& episode, const StepTrace* step, std::vector<double>& row) const;
  // The same from a view whose summary and insight the caller computed.
  void fill(const StepView& view, std::vector<double>& row) const;
  // The step a row records: its action and what it revealed (the series
  // action, item, pair, label and teacher).
  int action_of(const std::vector<double>& row) const;
  Observation observation_of(const std::vector<double>& row) const;

 private:
  const HubModel& model_;
  std::vector<int> widths_;
  std::vector<std::size_t> offsets_;
  std::size_t row_width_ = 0;
  std::shared_ptr<const ValueOrder> value_order_;  // shared by copies of the layout
  ParallelFor parallel_;
};

}  // namespace hublab
