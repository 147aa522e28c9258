#include "experiment/step_time.h"

#include <memory>

#include "belief/value_order.h"
#include "model/hub_model.h"
#include "policy/step_work.h"

namespace hublab {

StepTimes estimate_step_times(const Scenario& scenario, const std::vector<const PolicyFactory*>& policies) {
  const HubModel model(scenario, Selection::Specific);
  const std::unique_ptr<const ValueOrder> order = ValueOrder::keep(model.grid());
  StepTimes out;
  out.trace_seconds = best_arm_reference_seconds(model.grid(), order.get());
  for (const PolicyFactory* f : policies) {
    const StepWork w = f->step_work(scenario);
    StepTimeEstimate e{f->label(), 0.0, w.budget_seconds > 0.0, w.unmodelled};
    if (e.unmodelled.empty()) e.seconds = reference_step_seconds(w, out.trace_seconds);
    out.policies.push_back(e);
  }
  return out;
}

}  // namespace hublab
