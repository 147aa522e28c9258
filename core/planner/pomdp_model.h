// What POMCPOW needs of a model, all of it (planner/tiger_pomdp.h and
// examples/tiger hold complete models):
//   types     M::State: copyable (particles are copies);
//             M::Observation: default-constructible (the root's label),
//             copyable, and comparable with == (check_repeat_obs merges equal
//             observations, and tree reuse finds the one received);
//   members   int num_actions() const: actions are 0..num_actions()-1;
//             double discount() const: gamma in (0, 1];
//             bool is_terminal(const State&) const;
//             Transition<State, Observation> generate(const State&, int a, Rng&) const:
//               one step s -> (s', o, r), drawing only from the Rng given;
//             double observation_weight(const State& s, int a, const State& s', const Observation& o) const:
//               Z(o | s, a, s'), up to a factor that may depend on (a, o) but not on the states.
// Pomcpow checks each with a static_assert that names what is missing.
#pragma once

#include <concepts>

#include "random/rng.h"

namespace hublab::planner {

template <class State, class Observation>
struct Transition {
  State next;
  Observation observation;
  double reward = 0.0;
};

template <class M>
concept PomdpTypes = requires {
  typename M::State;
  typename M::Observation;
} && std::copyable<typename M::State> && std::copyable<typename M::Observation> &&
                     std::default_initializable<typename M::Observation> && std::equality_comparable<typename M::Observation>;

template <class M>
concept GenerativePomdp = PomdpTypes<M> && requires(const M& m, const typename M::State& s, int a, Rng& rng,
                                                    const typename M::Observation& o) {
  { m.num_actions() } -> std::convertible_to<int>;
  { m.discount() } -> std::convertible_to<double>;
  { m.is_terminal(s) } -> std::convertible_to<bool>;
  { m.generate(s, a, rng) } -> std::same_as<Transition<typename M::State, typename M::Observation>>;
  { m.observation_weight(s, a, s, o) } -> std::convertible_to<double>;
};

// The static_asserts: one message per requirement, in the order a model is written.
template <class M>
constexpr bool check_generative_pomdp() {
  static_assert(requires { typename M::State; }, "POMCPOW model: needs a type M::State");
  static_assert(requires { typename M::Observation; }, "POMCPOW model: needs a type M::Observation");
  if constexpr (requires {
                  typename M::State;
                  typename M::Observation;
                }) {
    using S = typename M::State;
    using O = typename M::Observation;
    static_assert(std::copyable<S>, "POMCPOW model: M::State must be copyable (particles are copies)");
    static_assert(std::default_initializable<O>, "POMCPOW model: M::Observation needs a default constructor (the root's label)");
    static_assert(std::copyable<O>, "POMCPOW model: M::Observation must be copyable");
    static_assert(std::equality_comparable<O>, "POMCPOW model: M::Observation needs operator== (equal observations share a node)");
    static_assert(requires(const M& m) { { m.num_actions() } -> std::convertible_to<int>; },
                  "POMCPOW model: needs int num_actions() const");
    static_assert(requires(const M& m) { { m.discount() } -> std::convertible_to<double>; },
                  "POMCPOW model: needs double discount() const");
    static_assert(requires(const M& m, const S& s) { { m.is_terminal(s) } -> std::convertible_to<bool>; },
                  "POMCPOW model: needs bool is_terminal(const State&) const");
    static_assert(requires(const M& m, const S& s, int a, Rng& rng) { { m.generate(s, a, rng) } -> std::same_as<Transition<S, O>>; },
                  "POMCPOW model: needs Transition<State, Observation> generate(const State&, int, Rng&) const");
    static_assert(requires(const M& m, const S& s, int a, const O& o) { { m.observation_weight(s, a, s, o) } -> std::convertible_to<double>; },
                  "POMCPOW model: needs double observation_weight(const State&, int, const State&, const Observation&) const");
  }
  return true;
}

}  // namespace hublab::planner
