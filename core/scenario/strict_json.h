// Reads JSON text for hublab's inputs (scenarios, session configs) more
// strictly than the JSON library's parse, and with every problem naming its
// field:
//   - a key twice in one object is an error ("steps: duplicate key"), where a
//     plain parse silently keeps the last value;
//   - a number beyond double range (1e999) is an error naming its field
//     ("teachers[0].beta: number out of range ..."), not the library's message;
//   - a syntax error says where (line and column, from the library).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace hublab {

// The document. Throws ScenarioError: field "<root>.<path>" (root: "" for the
// scenario's own fields, e.g. "config" for a session config), or
// `syntax_field` with "not valid JSON: ..." for a syntax error.
nlohmann::json parse_strict_json(const std::string& text, const std::string& root, const std::string& syntax_field);

}  // namespace hublab
