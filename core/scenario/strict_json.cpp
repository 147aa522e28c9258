#include "scenario/strict_json.h"

#include <set>
#include <vector>

#include "scenario/scenario_error.h"

namespace hublab {
namespace {

using json = nlohmann::json;

// A SAX handler that builds the document and knows, at every event, the path
// of the value it is reading.
class StrictBuilder {
 public:
  explicit StrictBuilder(std::string root) : root_(std::move(root)) {}

  bool null() { return add(json(nullptr)); }
  bool boolean(bool v) { return add(json(v)); }
  bool number_integer(json::number_integer_t v) { return add(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return add(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t&) { return add(json(v)); }
  bool string(json::string_t& v) { return add(json(std::move(v))); }
  bool binary(json::binary_t& v) { return add(json(std::move(v))); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) throw ScenarioError(path_with(k), "duplicate key (a key may appear once per object)");
    f.key = k;
    return true;
  }
  bool parse_error(std::size_t, const std::string& token, const nlohmann::detail::exception& e) {
    if (e.id == 406) throw ScenarioError(current_path(), "number out of range of a double (" + token + ")");
    // The library's text without its "[json.exception.parse_error.101] " tag, which names its code, not the input.
    std::string message = e.what();
    if (message.rfind("[json.exception.", 0) == 0 && message.find("] ") != std::string::npos) message.erase(0, message.find("] ") + 2);
    throw SyntaxError{message};
  }

  json take() { return std::move(doc_); }

  struct SyntaxError {
    std::string message;
  };

 private:
  struct Frame {
    json* node;
    std::string key;             // objects: the key being read
    std::set<std::string> keys;  // objects: the keys seen
  };

  // The path of the value about to be read: the root, then each open
  // container's position (an array's open child is its last element).
  std::string current_path() const {
    std::string p = root_;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.node->is_array()) {
        const std::size_t index = f.node->size() - (i + 1 < frames_.size() ? 1 : 0);
        // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "[" + s + "]" here.
        p += '[';
        p += std::to_string(index);
        p += ']';
      } else {
        if (!p.empty()) p += '.';
        p += f.key;
      }
    }
    return p.empty() ? "(document)" : p;
  }
  std::string path_with(const std::string& key) {
    Frame& f = frames_.back();
    const std::string saved = f.key;
    f.key = key;
    std::string p = current_path();
    f.key = saved;
    return p;
  }

  json* place(json v) {
    if (frames_.empty()) {
      doc_ = std::move(v);
      return &doc_;
    }
    json* parent = frames_.back().node;
    if (parent->is_array()) {
      parent->push_back(std::move(v));
      return &parent->back();
    }
    json& slot = (*parent)[frames_.back().key];
    slot = std::move(v);
    return &slot;
  }
  bool add(json v) {
    place(std::move(v));
    return true;
  }
  bool open(json container) {
    json* node = place(std::move(container));
    frames_.push_back({node, {}, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  std::string root_;
  json doc_;
  std::vector<Frame> frames_;
};

}  // namespace

json parse_strict_json(const std::string& text, const std::string& root, const std::string& syntax_field) {
  // The JSON library ends its input at a NUL byte, which would accept "{} \0 anything": JSON text holds none.
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw ScenarioError(syntax_field, "not valid JSON: a NUL byte at offset " + std::to_string(nul) + " (JSON text never holds one)");
  StrictBuilder builder(root);
  try {
    json::sax_parse(text, &builder);
  } catch (const StrictBuilder::SyntaxError& e) {
    throw ScenarioError(syntax_field, "not valid JSON: " + e.message);
  }
  return builder.take();
}

}  // namespace hublab
