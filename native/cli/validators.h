// Command-line checks whose messages a person can read (CLI11's own print
// bounds such as 1.797...e308 as 300 digits) and that reject, not silently
// change, what is out of range: a seed of -1 or 2^64 is an error, not 2^64 - 1;
// a memory limit of nan or 1e30 is an error, not undefined behaviour.
//
// Numbers are decimal everywhere. CLI11 converts integers with base 0, so
// "010" would be read as octal 8, "09" refused and "0x10" taken as 16; these
// validators run first (as transforms), refuse anything but decimal digits and
// hand CLI11 the digits without leading zeros. Floating-point options refuse
// hexadecimal ("0x1p4"), inf and nan the same way.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace hublab::cli {

// A finite decimal number in (0, max].
CLI::Validator positive_up_to(double max, const std::string& unit);
// A finite decimal number in [lo, hi].
CLI::Validator number_in(double lo, double hi);
// A decimal integer in [lo, hi] (as written: no rounding, no wrapping, no octal or hex).
CLI::Validator integer_in(long long lo, long long hi);

// A seed: decimal digits only (strtoull would accept and wrap "-1"), at most `max`.
CLI::Validator seed_up_to(std::uint64_t max = UINT64_MAX);

}  // namespace hublab::cli
