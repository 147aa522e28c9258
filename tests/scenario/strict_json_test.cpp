#include "scenario/strict_json.h"

#include <catch2/catch.hpp>

#include "scenario/presets.h"
#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"

using namespace hublab;

namespace {

// The field and reason of the error that parsing `text` throws.
std::string error_of(const std::string& text, const std::string& root = "") {
  try {
    parse_strict_json(text, root, "(document)");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("strict JSON reads what a plain parse reads") {
  const std::string text = preset_json("paper-recommendation");
  CHECK(parse_strict_json(text, "", "(document)") == nlohmann::json::parse(text));
  CHECK(parse_strict_json("[1, -2, 3.5, \"x\", null, true, {\"a\": []}]", "", "(document)") ==
        nlohmann::json::parse("[1, -2, 3.5, \"x\", null, true, {\"a\": []}]"));
  CHECK(parse_strict_json("7", "", "(document)") == 7);
}

TEST_CASE("a key twice in one object is an error naming it, at any depth") {
  CHECK(error_of(R"({"steps": 10, "name": "a", "steps": 20})") == "steps: duplicate key (a key may appear once per object)");
  CHECK(error_of(R"({"teachers": [{"beta": 1}, {"beta": 1, "cost": 0, "beta": 2}]})") ==
        "teachers[1].beta: duplicate key (a key may appear once per object)");
  CHECK(error_of(R"({"a": {"b": 1}, "c": {"b": 1}})") == "no error");  // the same key in two objects is fine
  CHECK(error_of(R"({"seed": 1, "seed": 2})", "config") == "config.seed: duplicate key (a key may appear once per object)");
}

TEST_CASE("a number beyond double range is an error naming its field") {
  CHECK(error_of(R"({"teachers": [{"beta": 1e999}]})") == "teachers[0].beta: number out of range of a double (1e999)");
  CHECK(error_of(R"({"grid": {"utility_levels": [0, 1, -1e999]}})") == "grid.utility_levels[2]: number out of range of a double (-1e999)");
  CHECK(error_of(R"({"discount": 1e400})") == "discount: number out of range of a double (1e400)");
  CHECK(error_of("1e999") == "(document): number out of range of a double (1e999)");
  CHECK(error_of(R"([[1, 2], [3, 1e999]])") == "[1][1]: number out of range of a double (1e999)");
}

TEST_CASE("a syntax error says where, under the syntax field") {
  const std::string e = error_of(R"({"items": ["a", "b"],)");
  CHECK(e.rfind("(document): not valid JSON: ", 0) == 0);
  CHECK(e.find("line 1") != std::string::npos);
}

TEST_CASE("scenarios are read strictly") {
  std::string text = preset_json("fruit");
  text.insert(text.find('{') + 1, "\"items\": [\"x\", \"y\"], ");
  CHECK_THROWS_WITH(parse_scenario(text, ValidationLimits{}), "items: duplicate key (a key may appear once per object)");
}

TEST_CASE("error messages are valid UTF-8 whatever the input") {
  CHECK(valid_utf8("a\xC3\xA9" "b") == "a\xC3\xA9" "b");
  CHECK(valid_utf8("\xE2\x82\xAC \xF0\x9F\x98\x80") == "\xE2\x82\xAC \xF0\x9F\x98\x80");
  CHECK(valid_utf8("x\xC3") == "x?");                  // cut short
  CHECK(valid_utf8("\xC0\xAF") == "??");               // overlong
  CHECK(valid_utf8("\xED\xA0\x80") == "???");          // a UTF-16 surrogate
  CHECK(valid_utf8("\xF4\x90\x80\x80") == "????");     // beyond U+10FFFF
  // A syntax error right after a cut multi-byte character (found by fuzz_session):
  // the parser's message quotes the partial token.
  const std::string e = error_of("{\"steps\": 1\xD6}");
  CHECK(valid_utf8(e) == e);
  CHECK_NOTHROW(nlohmann::json(e).dump());
}
