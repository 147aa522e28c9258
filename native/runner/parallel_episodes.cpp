#include "runner/parallel_episodes.h"

#include "runner/interrupt.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace hublab::cli {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void run_episodes(const ExperimentConfig& config, const std::vector<PolicyFactory>& factories,
                  const std::vector<EpisodeKey>& todo, int jobs, const std::function<void(const EpisodeRecord&)>& on_done) {
  // The models are read-only after construction and shared by every thread.
  const auto specific = std::make_shared<const HubModel>(config.scenario, Selection::Specific);
  const auto general = std::make_shared<const HubModel>(*specific, Selection::General);  // shares the grid
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mutex;

  auto worker = [&] {
    while (!failed && interrupt_signal() == 0) {
      const std::size_t i = next++;
      if (i >= todo.size()) return;
      const EpisodeKey& key = todo[i];
      try {
        const PolicyFactory& factory = factories[key.policy];
        const auto& model = factory.selection() == Selection::Specific ? specific : general;
        Episode episode(model, factory, config.tasks[key.task], config.seed, key.run, config.steps, steady_seconds);
        while (!episode.done() && interrupt_signal() == 0) episode.step();
        if (!episode.done()) return;  // interrupted: the episode is redone on --resume
        std::lock_guard<std::mutex> lock(mutex);
        on_done(episode.record());
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failed.exchange(true)) error = std::current_exception();
      }
    }
  };
  const int n = std::max(1, std::min<int>(jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> threads;
  for (int t = 1; t < n; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  if (interrupt_signal() != 0) throw Interrupted{interrupt_signal()};
}

}  // namespace hublab::cli
