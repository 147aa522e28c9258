// The one error type for bad scenarios and bad options: it names the offending
// field (a JSON-pointer-like path such as "teachers[1].beta") and the reason.
#pragma once

#include <stdexcept>
#include <string>

namespace hublab {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string field, std::string reason)
      : std::runtime_error(field + ": " + reason), field_(std::move(field)), reason_(std::move(reason)) {}
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string field_;
  std::string reason_;
};

}  // namespace hublab
