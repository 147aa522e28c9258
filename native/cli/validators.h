// Command-line checks whose messages a person can read (CLI11's own print
// bounds such as 1.797...e308 as 300 digits) and that reject, not silently
// change, what is out of range: a seed of -1 or 2^64 is an error, not 2^64 - 1;
// a memory limit of nan or 1e30 is an error, not undefined behaviour.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace hublab::cli {

// A finite number in (0, max].
CLI::Validator positive_up_to(double max, const std::string& unit);
// An integer in [lo, hi] (as written: no rounding, no wrapping).
CLI::Validator integer_in(long long lo, long long hi);

// A seed: digits only (strtoull would accept and wrap "-1"), at most `max`.
CLI::Validator seed_up_to(std::uint64_t max = UINT64_MAX);


}  // namespace hublab::cli
