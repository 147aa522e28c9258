// The original code's belief (PROTOCOL.md section 2), kept to explain the
// paper's late-episode curves: a bootstrap particle filter of joint states
// (utility vector, one distribution per arm) drawn from the prior, reweighted
// by each observation's likelihood and resampled (multinomial, as many draws
// as particles) after every step. A HUB's state never changes, so nothing
// ever adds a state back: resampling only loses states, and the filter
// grows more certain than the evidence warrants (with 10,000 particles on
// the paper's 5,832 states, 18% of the states, the true one perhaps among
// them, start with none). hublab's exact belief (ProductBelief) stays the
// default; ATS uses this only with belief=particles.
#pragma once

#include <cstdint>
#include <vector>

#include "model/hub_model.h"
#include "random/guided_cumulative.h"
#include "random/rng.h"

namespace hublab {

class ParticleBelief {
 public:
  // `particles` states drawn from the model's prior with a stream of `seed`.
  // Keeps a reference to `model`.
  ParticleBelief(const HubModel& model, int particles, std::uint64_t seed);

  // Reweights by the likelihood of `obs` after `action` and resamples. If no
  // particle can explain the observation (every weight 0), the particles stay
  // as they were and collapses() counts it.
  void update(int action, const Observation& obs);

  std::size_t size() const { return utility_.size(); }
  // Particle i: its utility vector and arm distributions (grid indices).
  std::uint32_t utility(std::size_t i) const { return utility_[i]; }
  const std::uint32_t* arms(std::size_t i) const { return arms_.data() + i * static_cast<std::size_t>(arms_per_state_); }
  // A particle drawn uniformly (they are equally weighted after resampling).
  std::size_t draw(Rng& rng) const { return static_cast<std::size_t>(rng.below(utility_.size())); }
  // How many different joint states the particles hold: O(particles), from
  // the state ids the particles carry (ATS reports it every step).
  std::size_t distinct_states() const;
  int collapses() const { return collapses_; }

 private:
  // Fills likelihoods_: each particle's likelihood of `obs` after `action`.
  void likelihoods(int action, const Observation& obs);

  const HubModel& model_;
  int arms_per_state_;
  Rng rng_;
  std::vector<std::uint32_t> utility_, arms_;
  std::vector<std::uint32_t> next_utility_, next_arms_;  // resampling scratch
  // Per particle, a dense id of its joint state among the prior's draws: equal
  // ids exactly when the states are equal, since states only ever get copied.
  std::vector<std::uint32_t> state_id_, next_state_id_;
  std::uint32_t prior_states_ = 0;  // the distinct states drawn from the prior (ids below it)
  std::vector<double> likelihoods_;  // the step's, per particle
  std::vector<double> by_index_;     // the step's, per distribution of the pulled arm or per utility hypothesis
  GuidedCumulative table_;            // their running sum, for the resampling draws
  int collapses_ = 0;
};

}  // namespace hublab
