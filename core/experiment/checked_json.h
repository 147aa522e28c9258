// Checked reads of JSON that hublab wrote but a person (or a disk) may have
// changed: a results file's configuration and records. A wrong type or an
// out-of-range number is a ScenarioError naming the field, never a silent
// conversion (a JSON float read as an int is undefined behaviour).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hublab::checked {

// d[key], which must exist; `where` names d in errors ("record" -> "record.codes").
const nlohmann::json& member(const nlohmann::json& d, const std::string& where, const char* key);
std::int64_t integer_in(const nlohmann::json& v, const std::string& field, std::int64_t lo, std::int64_t hi);
double finite_number(const nlohmann::json& v, const std::string& field);
std::string text(const nlohmann::json& v, const std::string& field);
// An array of finite numbers.
std::vector<double> numbers(const nlohmann::json& v, const std::string& field);

}  // namespace hublab::checked
