// The value of repeated questions (policy/repeated_queries.h): exact, with the
// pair chosen or drawn, against every answer sequence enumerated; sampled (for
// pulls), against the exact two-pull expectation within four standard errors;
// the best plan against its formula; stopping plans against every answer
// sequence with the stopping choice made after each (one question, one arm's
// pulls, and cross-checks of two teachers with the teacher chosen after each
// answer too); ATS's repeats option taking the plan exactly when it beats the
// search.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <vector>

#include "model/hub_model.h"
#include "policy/repeated_queries.h"
#include "registry/policy_registry.h"
#include "scenario/scenario_error.h"
#include "support/small_scenarios.h"

using namespace hublab;

namespace {

// P(label | belief, teacher, pair) the slow way: over every utility hypothesis.
double predictive(const HubModel& m, const ProductBelief& b, int teacher, int pair, int label) {
  double p = 0.0;
  for (Eigen::Index h = 0; h < b.utility_weights().size(); ++h)
    p += b.utility_weights()[h] * m.answer_probability(static_cast<std::size_t>(h), teacher, pair, label);
  return p;
}

// E[max_k mu_k after n answers of (teacher, pair)], every label sequence enumerated (2^n of them).
double chosen_brute_force(const HubModel& m, const ProductBelief& b, int teacher, int pair, int n) {
  if (n == 0) return b.arm_value_means().maxCoeff();
  double mean = 0.0;
  for (int label = 0; label < 2; ++label) {
    const double p = predictive(m, b, teacher, pair, label);
    if (p <= 0.0) continue;
    ProductBelief next = b;
    next.update_preference(teacher, pair, label);
    mean += p * chosen_brute_force(m, next, teacher, pair, n - 1);
  }
  return mean;
}

// E[max_k mu_k after n answers of `teacher`, each pair drawn from the profile], every (pair, label) sequence enumerated.
double drawn_brute_force(const HubModel& m, const ProductBelief& b, int teacher, int n) {
  if (n == 0) return b.arm_value_means().maxCoeff();
  double mean = 0.0;
  for (int q = 0; q < static_cast<int>(m.scenario().query_profile.size()); ++q)
    for (int label = 0; label < 2; ++label) {
      const double p = m.query_pair_probability(q) * predictive(m, b, teacher, q, label);
      if (p <= 0.0) continue;
      ProductBelief next = b;
      next.update_preference(teacher, q, label);
      mean += p * drawn_brute_force(m, next, teacher, n - 1);
    }
  return mean;
}

// The best value of "ask one of `actions`; after each answer stop (exploit for the rest of the steps) or ask
// one of them again, at most `most` answers", every answer sequence enumerated with the belief updated answer
// by answer.
// `root` >= 0: the first question is that one.
double stopping_brute_force(const HubModel& m, const ProductBelief& b, const std::vector<int>& actions, int steps_left, double g, int most,
                            int s = 0, int root = -1) {
  const double stop = std::pow(g, s) * discounted_steps(g, steps_left - s) * b.arm_value_means().maxCoeff();
  if (s == most) return stop;
  double best = s == 0 ? -INFINITY : stop;
  for (const int action : actions) {
    if (s == 0 && root >= 0 && action != root) continue;
    const int teacher = m.teacher_of(action);
    double ask = -std::pow(g, s) * m.query_cost(action);
    const int profile = static_cast<int>(m.scenario().query_profile.size());
    for (int q = 0; q < profile; ++q) {
      if (m.chooses_pairs() && q != m.pair_of(action)) continue;
      for (int label = 0; label < 2; ++label) {
        const double p = (m.chooses_pairs() ? 1.0 : m.query_pair_probability(q)) * predictive(m, b, teacher, q, label);
        if (p <= 0.0) continue;
        ProductBelief next = b;
        next.update_preference(teacher, q, label);
        ask += p * stopping_brute_force(m, next, actions, steps_left, g, most, s + 1);
      }
    }
    best = std::max(best, ask);
  }
  return best;
}

double stopping_brute_force(const HubModel& m, const ProductBelief& b, int action, int steps_left, double g, int most) {
  return stopping_brute_force(m, b, std::vector<int>{action}, steps_left, g, most);
}

// The best value of "pull `arm`; after each item seen stop (exploit for the rest of the steps) or pull
// again, at most `most` pulls", every item sequence enumerated with the belief updated item by item.
double pull_stopping_brute_force(const ProductBelief& b, int arm, int steps_left, double g, int most, int s = 0) {
  const double stop = std::pow(g, s) * discounted_steps(g, steps_left - s) * b.arm_value_means().maxCoeff();
  if (s == most) return stop;
  double pull = std::pow(g, s) * b.arm_value_mean(arm);
  const Eigen::VectorXd p = b.mean_distribution(arm);
  for (int item = 0; item < static_cast<int>(p.size()); ++item) {
    if (p[item] <= 0.0) continue;
    ProductBelief next = b;
    next.update_arm(arm, item);
    pull += p[item] * pull_stopping_brute_force(next, arm, steps_left, g, most, s + 1);
  }
  return s == 0 ? pull : std::max(stop, pull);
}

// The best of "ask a, answers saying nothing, s = 1..most times, then exploit".
double stall_value(const HubModel& m, const ProductBelief& b, int a, int steps_left, double g, int most) {
  double stall = -INFINITY;
  for (int s = 1; s <= std::min(most, steps_left); ++s)
    stall = std::max(stall, -m.query_cost(a) * discounted_steps(g, s) + std::pow(g, s) * b.arm_value_means().maxCoeff() * discounted_steps(g, steps_left - s));
  return stall;
}

// best_stopping_plan: the best stopping value among the actions worth more than stalling.
void check_best_stopping_plan(const HubModel& m, const RepeatedQueries& rq, const ProductBelief& b, int steps_left, int most) {
  const double g = m.discount();
  const auto plan = rq.best_stopping_plan(b, steps_left, g, most);
  double best = -INFINITY;
  int best_action = -1;
  for (int a = m.num_arms(); a < m.num_actions(); ++a) {
    const double v = rq.stopping_value(b, a, steps_left, g, most), stall = stall_value(m, b, a, steps_left, g, most);
    if (v > stall + 1e-9 * std::abs(stall) && v > best) {
      best = v;
      best_action = a;
    }
  }
  CHECK(plan.action == best_action);
  if (best_action >= 0) {
    CHECK(plan.stopping);
    CHECK(plan.value == best);
  }
}

ProductBelief some_evidence(const HubModel& m) {
  ProductBelief b(m);
  b.update_arm(0, 0);
  b.update_arm(1, 2);
  b.update_preference(0, 1, 0);
  return b;
}

// The hidden-beta HUB with the pair drawn or chosen, its repeated queries and some evidence.
struct Setup {
  explicit Setup(bool chosen)
      : scenario(chosen ? testing::with_agent_choice(testing::hidden_beta_scenario()) : testing::hidden_beta_scenario()),
        model(scenario, Selection::Specific), repeated(model), belief(some_evidence(model)) {}
  Scenario scenario;
  HubModel model;
  RepeatedQueries repeated;
  ProductBelief belief;
};

// `body` on both Setups, the pair chosen and drawn.
void with_each_pair_mode(const std::function<void(bool chosen, const HubModel&, const RepeatedQueries&, const ProductBelief&)>& body) {
  for (const bool chosen : {true, false}) {
    INFO((chosen ? "pair chosen" : "pair drawn"));
    const Setup setup(chosen);
    body(chosen, setup.model, setup.repeated, setup.belief);
  }
}

}  // namespace

TEST_CASE("repeated answers are valued exactly, the pair chosen or drawn: only the multiset of answers matters") {
  for (const bool chosen : {true, false}) {
    const Setup setup(chosen);
    const HubModel& m = setup.model;
    const RepeatedQueries& rq = setup.repeated;
    const ProductBelief& b = setup.belief;
    Rng unused(1);
    const std::vector<int> counts = chosen ? std::vector<int>{1, 2, 3, 5} : std::vector<int>{1, 2, 3};
    for (int a = m.num_arms(); a < m.num_actions(); ++a) {
      INFO(m.action_name(a));
      for (const int n : counts) REQUIRE(rq.exact(a, n));
      const std::vector<double> got = rq.expected_best_after(b, a, counts, 1, unused);
      for (std::size_t j = 0; j < counts.size(); ++j) {
        const double expected = chosen ? chosen_brute_force(m, b, m.teacher_of(a), m.pair_of(a), counts[j]) : drawn_brute_force(m, b, m.teacher_of(a), counts[j]);
        CHECK(got[j] == Approx(expected).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("repeated pulls are valued by sampling, within four standard errors") {
  const Scenario sc = testing::hidden_beta_scenario();
  const HubModel m(sc, Selection::Specific);
  const RepeatedQueries rq(m);
  const ProductBelief b = some_evidence(m);
  const int samples = 4000;
  Rng rng(11);
  for (int arm = 0; arm < m.num_arms(); ++arm) {
    INFO("arm " << arm);
    REQUIRE(!rq.exact(arm, 2));
    // Exact: each item drawn from the arm's posterior predictive, twice.
    double mean = 0.0, second = 0.0;
    for (int i1 = 0; i1 < m.grid().num_items(); ++i1) {
      const double p1 = b.mean_distribution(arm)[i1];
      if (p1 <= 0.0) continue;
      ProductBelief b1 = b;
      b1.update_arm(arm, i1);
      for (int i2 = 0; i2 < m.grid().num_items(); ++i2) {
        const double p2 = b1.mean_distribution(arm)[i2];
        if (p2 <= 0.0) continue;
        ProductBelief b2 = b1;
        b2.update_arm(arm, i2);
        const double v = b2.arm_value_means().maxCoeff();
        mean += p1 * p2 * v;
        second += p1 * p2 * v * v;
      }
    }
    const double se = std::sqrt(std::max(0.0, second - mean * mean) / samples);
    const double got = rq.expected_best_after(b, arm, {2}, samples, rng)[0];
    CHECK(std::abs(got - mean) <= 4.0 * se + 1e-12);
  }
}

TEST_CASE("the best repeated plan is the best of its formula over actions and counts") {
  const Scenario sc = testing::with_agent_choice(testing::hidden_beta_scenario());
  const HubModel m(sc, Selection::Specific);
  const RepeatedQueries rq(m);
  const ProductBelief b = some_evidence(m);
  Rng rng(3);
  const double g = m.discount();
  const int steps_left = 20;
  const auto plan = rq.best_plan(b, steps_left, g, 5);
  double best = -INFINITY;
  int best_action = -1, best_m = 0;
  for (int a = m.num_arms(); a < m.num_actions(); ++a) {
    const std::vector<double> after = rq.expected_best_after(b, a, {2, 4}, 1, rng);
    for (const int k : {2, 4}) {
      const double v = -m.query_cost(a) * discounted_steps(g, k) + std::pow(g, k) * after[k == 2 ? 0 : 1] * discounted_steps(g, steps_left - k);
      if (v > best) {
        best = v;
        best_action = a;
        best_m = k;
      }
    }
  }
  CHECK(plan.action == best_action);
  CHECK(plan.repeats == best_m);
  CHECK(plan.value == Approx(best).epsilon(1e-12));
  CHECK(rq.best_plan(b, steps_left, g, 1).action == -1);  // nothing to repeat
  CHECK(rq.best_plan(b, 2, g, 8).action == -1);           // no plan of 2 questions fits 2 steps and leaves one to exploit
  CHECK(rq.best_plan(b, 3, g, 8).repeats == 2);
}

TEST_CASE("stopping plans are valued exactly, the pair chosen or drawn, and beat every fixed count they contain") {
  with_each_pair_mode([](bool chosen, const HubModel& m, const RepeatedQueries& rq, const ProductBelief& b) {
    const double g = m.discount();
    Rng unused(1);  // the exact values draw nothing
    for (const int steps_left : {3, 40}) {
      const int most = chosen ? 5 : 3;
      for (int a = m.num_arms(); a < m.num_actions(); ++a) {
        INFO(m.action_name(a) << ", " << steps_left << " steps left");
        const double v = rq.stopping_value(b, a, steps_left, g, most);
        CHECK(v == Approx(stopping_brute_force(m, b, a, steps_left, g, std::min(most, steps_left))).epsilon(1e-12));
        // A fixed count m <= most is one of the stopping plan's policies.
        std::vector<int> counts;
        for (int k = 1; k <= most && k < steps_left; ++k) counts.push_back(k);
        const std::vector<double> after = rq.expected_best_after(b, a, counts, 1, unused);
        for (std::size_t j = 0; j < counts.size(); ++j) {
          const int k = counts[j];
          CHECK(v >= -m.query_cost(a) * discounted_steps(g, k) + std::pow(g, k) * after[j] * discounted_steps(g, steps_left - k) - 1e-9);
        }
      }
    }
    // One answer at most: the fixed plan of one question.
    const int a = m.num_arms();
    const double one = rq.expected_best_after(b, a, {1}, 1, unused)[0];
    CHECK(rq.stopping_value(b, a, 30, g, 1) == Approx(-m.query_cost(a) + g * one * discounted_steps(g, 29)).epsilon(1e-12));
    CHECK(rq.stopping_value(b, 0, 30, g, 4) == -INFINITY);  // a pull is no question
    check_best_stopping_plan(m, rq, b, 30, 4);
    CHECK(rq.best_stopping_plan(b, 30, g, 4).action >= 0);
  });
}

TEST_CASE("pulling one arm until stopping pays is valued exactly, and competes unguarded when asked") {
  const Setup setup(false);
  const HubModel& m = setup.model;
  const RepeatedQueries& rq = setup.repeated;
  const ProductBelief& b = setup.belief;
  const double g = m.discount();
  for (const int steps_left : {3, 40})
    for (int arm = 0; arm < m.num_arms(); ++arm)
      for (const int most : {1, 2, 4}) {
        INFO("arm " << arm << ", " << steps_left << " steps left, at most " << most);
        int pulls = -1;
        const double v = rq.pull_stopping_value(b, arm, steps_left, g, most, &pulls);
        CHECK(pulls == std::min(most, steps_left));
        CHECK(v == Approx(pull_stopping_brute_force(b, arm, steps_left, g, std::min(most, steps_left))).epsilon(1e-12));
        // Pulling the arm for every step left is one of its policies.
        CHECK(v >= b.arm_value_mean(arm) * discounted_steps(g, steps_left) - 1e-9);
      }
  CHECK(rq.pull_stopping_value(b, m.num_arms(), 40, g, 4) == -INFINITY);  // a question is no pull
  // With pulls the best plan is the best of the arms' values and the guarded questions'; without, never an arm.
  const auto with = rq.best_stopping_plan(b, 40, g, 4, {true, false}), without = rq.best_stopping_plan(b, 40, g, 4);
  double best_pull = -INFINITY;
  int best_arm = -1;
  for (int arm = 0; arm < m.num_arms(); ++arm) {
    const double v = rq.pull_stopping_value(b, arm, 40, g, 4);
    if (v > best_pull) {
      best_pull = v;
      best_arm = arm;
    }
  }
  CHECK(with.value == std::max(best_pull, without.value));
  CHECK(with.action == (best_pull > without.value ? best_arm : without.action));
  CHECK((without.action < 0 || !m.is_arm(without.action)));
}

TEST_CASE("cross-checks of two teachers are valued exactly, the pair chosen or drawn, and beat either teacher's plan") {
  with_each_pair_mode([](bool chosen, const HubModel& m, const RepeatedQueries& rq, const ProductBelief& b) {
    const double g = m.discount();
    const int a = m.num_arms();  // teacher 0's first question (its beta hidden among 3)
    // The same question of teacher 1 (beta known) and of teacher 2 (hidden among 2): both teachers' betas in the groups.
    for (const int other : {1, 2}) {
      int partner = -1;
      for (int x = m.num_arms(); x < m.num_actions(); ++x)
        if (m.teacher_of(x) == other && m.pair_of(x) == m.pair_of(a)) partner = x;
      REQUIRE(partner >= 0);
      for (const int steps_left : {3, 40}) {
        const int most = chosen ? 4 : 2;
        INFO("teachers 0 and " << other << ", " << steps_left << " steps left");
        int answers = -1, first = -2;
        const double v = rq.cross_check_value(b, a, partner, steps_left, g, most, &answers, &first);
        const int cut = std::min(most, steps_left);
        CHECK(answers == cut);
        CHECK(v == Approx(stopping_brute_force(m, b, {a, partner}, steps_left, g, cut)).epsilon(1e-12));
        // `first` is the better start: starting with it is worth v, with the other at most v.
        REQUIRE((first == a || first == partner));
        const int second = first == a ? partner : a;
        CHECK(stopping_brute_force(m, b, {a, partner}, steps_left, g, cut, 0, first) == Approx(v).epsilon(1e-12));
        CHECK(stopping_brute_force(m, b, {a, partner}, steps_left, g, cut, 0, second) <= v + 1e-12 * std::abs(v));
        const double single_a = rq.stopping_value(b, a, steps_left, g, most), single_b = rq.stopping_value(b, partner, steps_left, g, most);
        CHECK(v >= std::max(single_a, single_b) - 1e-9 * std::abs(v));
        CHECK(rq.cross_check_value(b, partner, a, steps_left, g, most) == Approx(v).epsilon(1e-12));
      }
      CHECK(rq.cross_check_value(b, 0, partner, 30, g, 3) == -INFINITY);  // a pull
    }
    CHECK(rq.cross_check_value(b, a, a, 30, g, 3) == -INFINITY);  // one teacher twice
  });
}

TEST_CASE("with cross-checks the best plan is the best question's cross-check when it beats every guarded plan") {
  // Free questions and a long horizon: cross-checks are worth most here.
  Scenario sc = testing::with_agent_choice(testing::hidden_beta_scenario());
  for (auto& t : sc.teachers) t.cost = 0.0;
  sc.discount = 0.999;
  const HubModel m(sc, Selection::Specific);
  const RepeatedQueries rq(m);
  ProductBelief b = some_evidence(m);
  const double g = m.discount();
  int crossed = 0;
  Rng world(3);
  const HubState truth = m.grid().state_of(sc.tasks[0]);
  for (int step = 0; step < 6; ++step) {
    const int steps_left = 200 - step, most = 6;
    const auto without = rq.best_stopping_plan(b, steps_left, g, most);
    // The expected plan, recomputed: the best question's (unguarded) cross-checks with each other teacher's
    // same question, each guarded against both questions' stalls, against the single plans.
    int best_question = -1;
    double best_single = -INFINITY;
    for (int x = m.num_arms(); x < m.num_actions(); ++x) {
      const double v = rq.stopping_value(b, x, steps_left, g, most);
      if (v > best_single) {
        best_single = v;
        best_question = x;
      }
    }
    double expected = without.value;
    int expected_partner = -1;
    for (int x = m.num_arms(); x < m.num_actions(); ++x) {
      if (m.teacher_of(x) == m.teacher_of(best_question) || m.pair_of(x) != m.pair_of(best_question)) continue;
      const double v = rq.cross_check_value(b, best_question, x, steps_left, g, most);
      const double stall = std::max(stall_value(m, b, best_question, steps_left, g, most), stall_value(m, b, x, steps_left, g, most));
      if (v > stall + 1e-9 * std::max(1.0, std::abs(stall)) && v > expected) {
        expected = v;
        expected_partner = x;
      }
    }
    const auto with = rq.best_stopping_plan(b, steps_left, g, most, {false, true});
    INFO("step " << step);
    CHECK(with.value == expected);
    CHECK((with.partner >= 0) == (expected_partner >= 0));
    if (with.partner >= 0) {
      ++crossed;
      CHECK(((with.action == best_question && with.partner == expected_partner) || (with.action == expected_partner && with.partner == best_question)));
    }
    const int action = with.action >= 0 ? with.action : m.num_arms();
    const Observation o = m.sample_observation(truth, action, world);
    b.update(action, o);
  }
  CHECK(crossed > 0);  // the cross-check branch is exercised
}

TEST_CASE("a stopping plan worth no more than stalling for its steps is left out") {
  // Every utility below zero, so that a free question is worth more than a pull for the delay
  // alone, and one teacher known to answer at random (beta 0): its plans are worth exactly a stall.
  Scenario sc = testing::hidden_beta_scenario();
  for (auto& t : sc.teachers) t.cost = 0.0;
  sc.teachers[1].beta = 0.0;
  for (auto& levels : sc.utility_levels)
    for (double& u : levels) u -= 10.0;
  sc.tasks.clear();
  const HubModel m(sc, Selection::Specific);
  const RepeatedQueries rq(m);
  const ProductBelief b = some_evidence(m);
  REQUIRE(b.arm_value_means().maxCoeff() < 0.0);
  const double g = m.discount();
  int stalls = 0;
  for (int a = m.num_arms(); a < m.num_actions(); ++a) {
    const double v = rq.stopping_value(b, a, 30, g, 4), stall = stall_value(m, b, a, 30, g, 4);
    INFO(m.action_name(a) << ": " << v << " against stalling " << stall);
    CHECK(v >= stall - 1e-9 * std::abs(stall));  // stalling is one of the plan's policies
    if (m.teacher_of(a) == 1) {
      CHECK(v == Approx(stall).epsilon(1e-12));
      ++stalls;
    }
  }
  CHECK(stalls > 0);
  check_best_stopping_plan(m, rq, b, 30, 4);
  CHECK(m.teacher_of(rq.best_stopping_plan(b, 30, g, 4).action) != 1);

  // Every teacher known to answer at random: every plan is worth a stall, and none is taken.
  for (auto& t : sc.teachers) {
    t.beta = 0.0;
    t.beta_candidates.clear();
    t.beta_prior.clear();
  }
  const HubModel random_teachers(sc, Selection::Specific);
  const RepeatedQueries rq_random(random_teachers);
  const ProductBelief b_random = some_evidence(random_teachers);
  for (int a = random_teachers.num_arms(); a < random_teachers.num_actions(); ++a) {
    const double v = rq_random.stopping_value(b_random, a, 30, g, 4);
    REQUIRE(std::isfinite(v));
    CHECK(v == Approx(stall_value(random_teachers, b_random, a, 30, g, 4)).epsilon(1e-12));
  }
  CHECK(rq_random.best_stopping_plan(b_random, 30, g, 4).action == -1);
}

TEST_CASE("a stopping plan's answers are cut to its work budget, and the cut is what it values") {
  const Setup setup(false);  // drawn pairs: many outcome types, so a long plan exceeds the budget
  const HubModel& m = setup.model;
  const double g = m.discount();
  const int a = m.num_arms();
  int answers = -1;
  const double v = setup.repeated.stopping_value(setup.belief, a, 900, g, 500, &answers);
  INFO("answers " << answers);
  REQUIRE(answers >= 1);
  CHECK(answers < 500);
  CHECK(v == setup.repeated.stopping_value(setup.belief, a, 900, g, answers));
  int more = -1;
  setup.repeated.stopping_value(setup.belief, a, 900, g, answers + 1, &more);
  CHECK(more == answers);  // one more does not fit either
  const auto plan = setup.repeated.best_stopping_plan(setup.belief, 900, g, 500);
  if (plan.action == a) CHECK(plan.repeats == answers);
  CHECK(setup.repeated.stopping_value(setup.belief, a, 3, g, 500, &answers) > -INFINITY);
  CHECK(answers == 3);  // the steps left cut it too
}

TEST_CASE("ats repeats takes the repeated plan exactly when it beats every root action") {
  // Free questions and a long horizon, where two answers can be worth more than one.
  Scenario sc = testing::with_agent_choice(testing::hidden_beta_scenario());
  sc.discount = 0.999;
  for (auto& t : sc.teachers) t.cost = 0.0;
  const HubModel m(sc, Selection::Specific);
  const int steps = 200;
  const int mode = GENERATE(0, 1, 2, 3);  // fixed counts, stopping plans, with pulls, with cross-checks
  const bool stopping = mode > 0, pulls = mode == 2, cross = mode == 3;
  INFO("mode " << mode);
  // Pull plans beat a search of 2 queries at every step here: this search has 50.
  const std::string queries = pulls ? "queries=50" : "queries=2";
  const PolicyFactory plain(parse_policy_spec("ats-posterior:" + queries), sc);
  const char* spec[] = {",repeats=4", ",repeats=4,stopping=1", ",repeats=4,stopping=1,pulls=1", ",repeats=4,stopping=1,cross=1"};
  const PolicyFactory repeats(parse_policy_spec("ats-posterior:" + queries + spec[mode]), sc);
  const RepeatedQueries rq(m);
  ProductBelief b(m);
  const HubState truth = m.grid().state_of(sc.tasks[0]);
  Rng world(5);
  auto p = plain.make(PolicyContext{m, 9, 0, steps, nullptr, {}});
  auto r = repeats.make(PolicyContext{m, 9, 0, steps, nullptr, {}});
  int took = 0, kept = 0, took_new_kind = 0;  // the last: a pull plan (mode 2) or a cross-check (mode 3)
  // Two planner searches of 2 queries each: few enough that the repeated plan sometimes wins.
  for (int step = 0; step < 12; ++step) {
    const int a_plain = p->act(b);
    const int a = r->act(b);
    double best_q = -INFINITY;
    for (const auto& x : p->inspect().actions) best_q = std::max(best_q, x.value);
    const auto plan = stopping ? rq.best_stopping_plan(b, steps - step, m.discount(), 4, {pulls, cross}) : rq.best_plan(b, steps - step, m.discount(), 4);
    const bool take = plan.action >= 0 && plan.value > best_q;
    CHECK(a == (take ? plan.action : a_plain));
    (take ? took : kept)++;
    if (take && (pulls ? m.is_arm(plan.action) : cross && plan.partner >= 0)) ++took_new_kind;
    // Both follow the same history (the plain policy's tree is rebuilt from it when its action differs).
    const Observation o = m.sample_observation(truth, a, world);
    b.update(a, o);
    p->observe(a, o);
    r->observe(a, o);
  }
  CHECK(took > 0);  // both branches are exercised here
  CHECK(kept > 0);
  if (pulls || cross) CHECK(took_new_kind > 0);
}

TEST_CASE("ats repeats needs posterior leaves and expected backups") {
  const Scenario sc = testing::hidden_beta_scenario();
  try {
    PolicyFactory(parse_policy_spec("ats:repeats=4"), sc);
    FAIL("accepted");
  } catch (const ScenarioError& e) {
    CHECK(e.field().find("repeats") != std::string::npos);
  }
  CHECK_NOTHROW(PolicyFactory(parse_policy_spec("ats-posterior:repeats=4"), sc));
  try {
    PolicyFactory(parse_policy_spec("ats-posterior:stopping=1"), sc);
    FAIL("accepted");
  } catch (const ScenarioError& e) {
    CHECK(e.field().find("stopping") != std::string::npos);
  }
  try {
    PolicyFactory(parse_policy_spec("ats-posterior:repeats=4,cross=1"), sc);
    FAIL("accepted");
  } catch (const ScenarioError& e) {
    CHECK(e.field().find("cross") != std::string::npos);
  }
  try {
    PolicyFactory(parse_policy_spec("ats-posterior:repeats=4,pulls=1"), sc);
    FAIL("accepted");
  } catch (const ScenarioError& e) {
    CHECK(e.field().find("pulls") != std::string::npos);
  }
}
