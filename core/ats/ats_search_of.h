// AtsSearch for one backup rule: the planner itself, and make_search and
// search_bytes, included by the one file that compiles each rule's search.
#pragma once

#include "ats/ats_search.h"
#include "planner/pomcpow.h"

namespace hublab {

template <class Backup>
class AtsSearchOf final : public AtsSearch {
 public:
  using Planner = planner::Pomcpow<HubPlanningModel, Backup, HubNodeData>;
  AtsSearchOf(const HubPlanningModel& model, const planner::PomcpowOptions& options) : planner_(model, options) {}
  int plan(const AtsRoots& roots, HubLeafEstimator& estimator) override { return planner_.plan(roots, estimator); }
  void advance(int action, HubPlanningModel::Observation observation) override { planner_.advance(action, observation); }
  planner::TreeSummary summary() const override { return planner_.summary(); }
  int planning_depth() const override { return planner_.planning_depth(); }

 private:
  Planner planner_;
};

template <class Backup>
std::unique_ptr<AtsSearch> make_search(const HubPlanningModel& model, const planner::PomcpowOptions& options) {
  return std::make_unique<AtsSearchOf<Backup>>(model, options);
}

template <class Backup>
double search_bytes(const planner::TreeSize& t, int num_actions, bool reuse_tree) {
  return AtsSearchOf<Backup>::Planner::memory_bytes(t, num_actions, reuse_tree);
}

}  // namespace hublab
