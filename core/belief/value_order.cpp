#include "belief/value_order.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hublab {

void sort_into_tie_groups(const HypothesisGrid& grid, std::size_t plain, Eigen::VectorXd& values, std::vector<std::uint32_t>& order,
                          std::vector<std::uint32_t>& sizes) {
  const auto nd = static_cast<Eigen::Index>(grid.num_distributions());
  values.noalias() = grid.distributions() * grid.utilities().row(static_cast<Eigen::Index>(plain)).transpose();
  order.resize(static_cast<std::size_t>(nd));
  for (Eigen::Index d = 0; d < nd; ++d) order[static_cast<std::size_t>(d)] = static_cast<std::uint32_t>(d);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return values[a] < values[b]; });
  sizes.clear();
  for (std::size_t g = 0; g < order.size();) {
    std::size_t end = g + 1;
    const double v0 = values[order[g]];
    while (end < order.size() && values[order[end]] - v0 <= kValueTieTolerance * (1.0 + std::abs(v0))) ++end;
    // Members by index: the library's order of equal values is its own.
    if (end - g > 1) std::sort(order.begin() + static_cast<std::ptrdiff_t>(g), order.begin() + static_cast<std::ptrdiff_t>(end));
    sizes.push_back(static_cast<std::uint32_t>(end - g));
    g = end;
  }
}

namespace {

// 2 bytes per distribution and per tie group (at most one per distribution) of each utility vector, and 8 per vector.
double order_bytes(double vectors, double distributions) {
  if (distributions > std::numeric_limits<std::uint16_t>::max()) return std::numeric_limits<double>::infinity();
  return vectors * (2.0 * 2.0 * distributions + 8.0);
}

}  // namespace

double ValueOrder::memory_bytes(const HypothesisGrid& grid) {
  return order_bytes(static_cast<double>(grid.num_plain_utility_vectors()), static_cast<double>(grid.num_distributions()));
}

double ValueOrder::memory_bytes(const GridCounts& grid) { return order_bytes(grid.utility_vectors / grid.beta_profiles, grid.distributions); }

ValueOrder::ValueOrder(const HypothesisGrid& grid) : distributions_(grid.num_distributions()) {
  if (distributions_ > std::numeric_limits<std::uint16_t>::max()) throw std::invalid_argument("ValueOrder: more than 65,535 distributions");
  const std::size_t vectors = grid.num_plain_utility_vectors();
  order_.reserve(vectors * distributions_);
  group_begin_.reserve(vectors + 1);
  group_begin_.push_back(0);
  Eigen::VectorXd values;
  std::vector<std::uint32_t> order, sizes;
  for (std::size_t p = 0; p < vectors; ++p) {
    sort_into_tie_groups(grid, p, values, order, sizes);
    order_.insert(order_.end(), order.begin(), order.end());
    sizes_.insert(sizes_.end(), sizes.begin(), sizes.end());
    group_begin_.push_back(sizes_.size());
  }
  sizes_.shrink_to_fit();
}

}  // namespace hublab
