#include "cli/validators.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "policy/policy_options.h"

namespace hublab::cli {
namespace {

// Decimal digits with an optional leading '-', or nothing: the sign and the
// digits without leading zeros ("010" -> "10", "-007" -> "-7", "000" -> "0").
std::string decimal_digits(const std::string& text) {
  const std::size_t start = !text.empty() && text[0] == '-' ? 1 : 0;
  if (text.size() == start || text.find_first_not_of("0123456789", start) != std::string::npos) return {};
  std::size_t first = text.find_first_not_of('0', start);
  if (first == std::string::npos) first = text.size() - 1;
  const std::string digits = text.substr(first);
  return start == 1 && digits != "0" ? "-" + digits : digits;
}

// A number as a person writes it in decimal: digits, '.', a sign and an exponent.
bool decimal_number(const std::string& text) {
  return !text.empty() && text.find_first_not_of("0123456789.+-eE") == std::string::npos;
}

// A finite decimal number, or nullopt-like false.
bool parse_finite(const std::string& text, double& x) {
  if (!decimal_number(text)) return false;
  char* end = nullptr;
  errno = 0;
  x = std::strtod(text.c_str(), &end);
  return *end == '\0' && errno != ERANGE && std::isfinite(x);
}

}  // namespace

CLI::Validator positive_up_to(double max, const std::string& unit) {
  const std::string bounds = "a number in (0, " + format_number(max) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [max, bounds](std::string& text) -> std::string {
        double x = 0.0;
        if (!parse_finite(text, x) || !(x > 0.0) || x > max) return "must be " + bounds + ", not " + text;
        return {};
      },
      bounds);
}

CLI::Validator number_in(double lo, double hi) {
  const std::string bounds = "a number in [" + format_number(lo) + ", " + format_number(hi) + "]";
  return CLI::Validator(
      [lo, hi, bounds](std::string& text) -> std::string {
        double x = 0.0;
        if (!parse_finite(text, x) || x < lo || x > hi) return "must be " + bounds + ", not " + text;
        return {};
      },
      bounds);
}

CLI::Validator integer_in(long long lo, long long hi) {
  const std::string bounds = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, bounds](std::string& text) -> std::string {
        const std::string digits = decimal_digits(text);
        errno = 0;
        const long long x = digits.empty() ? 0 : std::strtoll(digits.c_str(), nullptr, 10);
        if (digits.empty() || errno == ERANGE || x < lo || x > hi) return "must be " + bounds + ", not " + text;
        text = digits;
        return {};
      },
      bounds);
}

CLI::Validator seed_up_to(std::uint64_t max) {
  const std::string bounds = "an integer in [0, " + std::to_string(max) + "]";
  return CLI::Validator(
      [max, bounds](std::string& text) -> std::string {
        const std::string digits = decimal_digits(text);
        const bool ok = !digits.empty() && digits[0] != '-' && digits.size() <= 20;
        errno = 0;
        const unsigned long long x = ok ? std::strtoull(digits.c_str(), nullptr, 10) : 0;
        if (!ok || errno == ERANGE || x > max) return "must be " + bounds + ", not " + text;
        text = digits;
        return {};
      },
      bounds);
}

}  // namespace hublab::cli
