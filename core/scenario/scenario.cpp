#include "scenario/scenario.h"

#include <functional>

namespace hublab {

std::vector<QueryPair> uniform_query_profile(int num_items) {
  std::vector<QueryPair> pairs;
  for (int i = 0; i < num_items; ++i)
    for (int j = 0; j < num_items; ++j)
      if (i != j) pairs.push_back({i, j, 1.0});
  return pairs;
}

std::vector<std::vector<double>> simplex_grid(int num_items, int resolution) {
  std::vector<std::vector<double>> out;
  std::vector<int> counts(static_cast<std::size_t>(num_items), 0);
  // Fill entries left to right; the last entry takes what remains.
  std::function<void(int, int)> fill = [&](int index, int remaining) {
    if (index == num_items - 1) {
      counts[static_cast<std::size_t>(index)] = remaining;
      std::vector<double> d;
      for (int c : counts) d.push_back(static_cast<double>(c) / resolution);
      out.push_back(std::move(d));
      return;
    }
    for (int c = 0; c <= remaining; ++c) {
      counts[static_cast<std::size_t>(index)] = c;
      fill(index + 1, remaining - c);
    }
  };
  if (num_items > 0 && resolution > 0) fill(0, resolution);
  return out;
}

double simplex_grid_size(int num_items, int resolution) {
  double size = 1.0;  // C(r + n - 1, n - 1) as a running product
  for (int k = 1; k < num_items; ++k) size = size * (resolution + k) / k;
  return size;
}

double utility_vector_count(const std::vector<std::vector<double>>& utility_levels) {
  double count = 1.0;
  for (const auto& levels : utility_levels) count *= static_cast<double>(levels.size());
  return count;
}

}  // namespace hublab
