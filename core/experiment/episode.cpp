#include "experiment/episode.h"

#include <stdexcept>

namespace hublab {
namespace {

// FNV-1a: a stable hash of the task name (std::hash differs across libraries).
std::uint64_t hash_name(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

}  // namespace

std::uint64_t episode_seed(std::uint64_t master_seed, const std::string& task, int run, Stream stream) {
  return derive_seed(master_seed, {hash_name(task), static_cast<std::uint64_t>(run), static_cast<std::uint64_t>(stream)});
}

int step_code(const HubModel& model, int action, const Observation& obs) {
  return model.is_arm(action) ? action : model.num_arms() + obs.teacher;
}

EpisodeRecord run_episode(const PolicyFactory& factory, const HubModel& model, const Task& task, std::uint64_t master_seed,
                          int run, int steps, const std::function<void(const StepTrace&)>& on_step,
                          const std::function<double()>& clock) {
  if (model.selection() != factory.selection())
    throw std::invalid_argument("run_episode: the model's selection mode differs from the policy's");
  const HubState truth = model.grid().state_of(task);
  Environment world(model, truth, episode_seed(master_seed, task.name, run, Stream::World));
  ProductBelief belief(model);
  const PolicyContext ctx{model, episode_seed(master_seed, task.name, run, Stream::Policy), run, steps,
                          factory.reads_truth() ? &truth : nullptr, clock};
  auto policy = factory.make(ctx);

  EpisodeRecord rec;
  rec.policy = factory.label();
  rec.task = task.name;
  rec.run = run;
  rec.codes.reserve(static_cast<std::size_t>(steps));
  double discount = 1.0;
  for (int t = 1; t <= steps; ++t) {
    const int action = policy->act(belief);
    const StepOutcome out = world.step(action);
    belief.update(action, out.observation);
    policy->observe(action, out.observation);
    discount *= model.discount();  // the paper's convention: gamma^t from t = 1
    rec.sampled_discounted += discount * out.reward;
    rec.sampled_undiscounted += out.reward;
    rec.codes.push_back(step_code(model, action, out.observation));
    if (on_step) on_step(StepTrace{t, action, out.observation, out.reward, out.expected_reward, &belief});
  }
  const Estimates est = policy->estimates(belief);
  rec.utility_estimate.assign(est.utility.data(), est.utility.data() + est.utility.size());
  rec.arm_value_estimate.assign(est.arm_values.data(), est.arm_values.data() + est.arm_values.size());
  return rec;
}

}  // namespace hublab
