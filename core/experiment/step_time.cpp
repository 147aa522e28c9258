#include "experiment/step_time.h"

#include <memory>

#include "belief/product_belief.h"
#include "belief/value_order.h"
#include "experiment/series.h"
#include "model/hub_model.h"
#include "policy/step_work.h"

namespace hublab {

StepTimes estimate_step_times(const Scenario& scenario, const std::vector<const PolicyFactory*>& policies) {
  const GridCounts g = grid_counts(scenario);
  StepTimes out;
  double work = 0.0;
  if (ValueOrder::kept_bytes(g, ValueOrder::kDefaultBudgetBytes) > 0.0) {  // the tie groups need the grid
    const HubModel model(scenario, Selection::Specific);
    const std::unique_ptr<const ValueOrder> order = ValueOrder::keep(model.grid());
    out.trace_seconds = best_arm_reference_seconds(model.grid(), order.get());
    work = ProductBelief::best_arm_probabilities_work(model.grid(), order.get());
  } else {
    out.trace_seconds = best_arm_reference_seconds_unordered(g);
    work = unordered_best_arm_work(g);
  }
  out.trace_refused = work > kMaxSeriesStepWork;
  for (const PolicyFactory* f : policies) {
    const StepWork w = f->step_work(scenario);
    StepTimeEstimate e{f->label(), 0.0, false, w.unmodelled};
    if (e.unmodelled.empty()) {
      e.seconds = reference_step_seconds(w, out.trace_seconds);  // at most the budget
      e.budget = w.budget_seconds > 0.0 && e.seconds >= w.budget_seconds;
    }
    out.policies.push_back(e);
  }
  return out;
}

}  // namespace hublab
