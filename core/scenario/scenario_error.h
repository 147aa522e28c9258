// The one error type for bad scenarios and bad options: it names the offending
// field (a JSON-pointer-like path such as "teachers[1].beta") and the reason.
#pragma once

#include <stdexcept>
#include <string>

namespace hublab {

// `text` with every byte that is not part of a well-formed UTF-8 sequence
// replaced by '?': messages quote input (a JSON parser's last token can end
// inside a multi-byte character), and they must stay valid text wherever they
// go (a JSON reply to the browser, a terminal).
std::string valid_utf8(const std::string& text);

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string field, std::string reason)
      : std::runtime_error(valid_utf8(field) + ": " + valid_utf8(reason)), field_(valid_utf8(field)), reason_(valid_utf8(reason)) {}
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string field_;
  std::string reason_;
};

}  // namespace hublab
