#include "cli/validators.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "policy/policy_options.h"

namespace hublab::cli {

CLI::Validator positive_up_to(double max, const std::string& unit) {
  const std::string bounds = "a number in (0, " + format_number(max) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [max, bounds](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(x) || !(x > 0.0) || x > max)
          return "must be " + bounds + ", not " + text;
        return {};
      },
      bounds);
}

CLI::Validator integer_in(long long lo, long long hi) {
  const std::string bounds = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, bounds](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long x = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno == ERANGE || x < lo || x > hi) return "must be " + bounds + ", not " + text;
        return {};
      },
      bounds);
}

CLI::Validator seed_up_to(std::uint64_t max) {
  const std::string bounds = "an integer in [0, " + std::to_string(max) + "]";
  return CLI::Validator(
      [max, bounds](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 20 && text.find_first_not_of("0123456789") == std::string::npos;
        errno = 0;
        const unsigned long long x = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
        if (!digits || errno == ERANGE || x > max) return "must be " + bounds + ", not " + text;
        return {};
      },
      bounds);
}

}  // namespace hublab::cli
