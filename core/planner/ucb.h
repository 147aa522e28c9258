// UCB1's exploration bonus, c sqrt(log N(h) / N(ha)), as POMCPOW chooses
// among the actions tried at a node: its two factors tabulated for the small
// counts that dominate a search.
#pragma once

#include <array>
#include <cmath>

namespace hublab::planner {

// sqrt(log n) and 1 / sqrt(n) for the small counts that dominate UCB, computed
// once per program (the same bits as computing them each time).
struct UcbTables {
  static constexpr int kSize = 4096;
  std::array<double, kSize> sqrt_log{};  // 0 for n <= 1
  std::array<double, kSize> inverse_sqrt{};
  UcbTables() {
    for (int n = 2; n < kSize; ++n) sqrt_log[static_cast<std::size_t>(n)] = std::sqrt(std::log(static_cast<double>(n)));
    for (int n = 1; n < kSize; ++n) inverse_sqrt[static_cast<std::size_t>(n)] = 1.0 / std::sqrt(static_cast<double>(n));
  }
};
inline const UcbTables& ucb_tables() {
  static const UcbTables tables;
  return tables;
}

// sqrt(log n) and 1 / sqrt(n), for any n >= 1 (tabulated below UcbTables::kSize: the same bits).
inline double sqrt_log_of(const UcbTables& t, int n) {
  return n < UcbTables::kSize ? t.sqrt_log[static_cast<std::size_t>(n)] : std::sqrt(std::log(static_cast<double>(n)));
}
inline double inverse_sqrt_of(const UcbTables& t, int n) {
  return n < UcbTables::kSize ? t.inverse_sqrt[static_cast<std::size_t>(n)] : 1.0 / std::sqrt(static_cast<double>(n));
}

}  // namespace hublab::planner
