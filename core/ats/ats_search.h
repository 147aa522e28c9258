// The search an AtsPolicy runs each step: POMCPOW on the HUB planning model
// with the HUB leaf estimator, under one of the two backup rules
// (planner/backups.h). Behind one small interface so that each rule's
// planner is compiled in a file of its own (ats_search_sampled.cpp,
// ats_search_expected.cpp): GCC's inlining budget is per file, and with both
// planners in one file the search's inner calls (UCB, the generative step,
// the cumulative draws) were no longer inlined, 4% more instructions per
// query (callgrind, `hublab run paper-recommendation -p ats -n 20`).
#pragma once

#include <memory>

#include "ats/hub_planning_model.h"
#include "ats/leaf_values.h"
#include "belief/particle_belief.h"
#include "planner/backups.h"
#include "planner/pomcpow_options.h"
#include "planner/search_tree.h"
#include "planner/tree_size.h"

namespace hublab {

// Where a search draws its root particles: the exact belief (through the
// planning model's tables), or the original code's particle filter.
struct AtsRoots {
  HubPlanningModel& planning;
  const ParticleBelief* filter = nullptr;  // null: the exact belief
  HubPlanningModel::State operator()(Rng& rng) const {
    if (!filter) return planning.sample_particle(rng);
    const std::size_t i = filter->draw(rng);
    return planning.add_particle(filter->utility(i), filter->arms(i));
  }
};

class AtsSearch {
 public:
  virtual ~AtsSearch() = default;
  // Searches from `roots` and returns the action to take.
  virtual int plan(const AtsRoots& roots, HubLeafEstimator& estimator) = 0;
  // What happened: the tree reuse of Pomcpow::advance.
  virtual void advance(int action, HubPlanningModel::Observation observation) = 0;
  virtual planner::TreeSummary summary() const = 0;
  virtual int planning_depth() const = 0;
};

// The search of backup rule `Backup` (`model` must outlive it), and the
// bytes its tree takes at size `t` (Pomcpow::memory_bytes). Compiled for
// planner::SampledBackup and planner::ExpectedBackup only, one file each.
template <class Backup>
std::unique_ptr<AtsSearch> make_search(const HubPlanningModel& model, const planner::PomcpowOptions& options);
template <class Backup>
double search_bytes(const planner::TreeSize& t, int num_actions, bool reuse_tree);

}  // namespace hublab
