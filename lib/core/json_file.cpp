#include "core/json_file.hpp"

#include <ios>
#include <set>
#include <vector>

#include "core/input_file.hpp"
#include "core/validation_error.hpp"

namespace hardpack {
namespace {

using nlohmann::json;

// Follows the parser through the document (the parser callback's events) to know the key path of the
// value being read, the keys already seen in each open object, and the depth.
class KeyPathTracker {
 public:
  bool operator()(int, json::parse_event_t event, const json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (levels_.size() >= json_max_depth)
          throw ValidationError(prefix() + "nested deeper than " + std::to_string(json_max_depth) + " arrays and objects");
        levels_.push_back({event == json::parse_event_t::object_start, {}, 0, {}});
        break;
      case json::parse_event_t::key:
        levels_.back().key = parsed.get<std::string>();
        if (!levels_.back().keys.insert(levels_.back().key).second)
          throw ValidationError(prefix() + "duplicate key (a key may appear once in an object)");
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        levels_.pop_back();
        next_entry();
        break;
      case json::parse_event_t::value:
        next_entry();
        break;
    }
    return true;
  }

  // The key path of the value being read, "particles.radii[3]"; "" at the top level.
  std::string key_path() const {
    std::string path;
    for (const Level& level : levels_) {
      if (!level.object) path += "[" + std::to_string(level.index) + "]";
      else if (!level.key.empty()) path += (path.empty() ? "" : ".") + level.key;
    }
    return path;
  }
  std::string prefix() const { return key_path().empty() ? "" : key_path() + ": "; }

 private:
  struct Level {
    bool object;
    std::string key;          // objects: the key being read
    std::size_t index;        // arrays: the entry being read
    std::set<std::string> keys;  // objects: the keys read so far
  };

  void next_entry() {
    if (!levels_.empty() && !levels_.back().object) ++levels_.back().index;
  }

  std::vector<Level> levels_;
};

// The JSON library's message without its "[json.exception.parse_error.101] " prefix.
std::string library_reason(const json::exception& error) {
  const std::string text = error.what();
  const std::size_t end = text.find("] ");
  return end == std::string::npos ? text : text.substr(end + 2);
}

// The number in "number overflow parsing '1e400'".
std::string quoted_token(const std::string& text) {
  const std::size_t first = text.find('\''), last = text.rfind('\'');
  return first == std::string::npos || last <= first ? std::string() : text.substr(first + 1, last - first - 1);
}

}  // namespace

json load_json(const std::string& path) {
  std::ifstream in = open_input_file(path);
  KeyPathTracker tracker;
  try {
    return json::parse(in, [&tracker](int depth, json::parse_event_t event, json& parsed) {
      return tracker(depth, event, parsed);
    });
  } catch (const ValidationError& error) {
    throw ValidationError(path + ": " + error.what());
  } catch (const json::out_of_range& error) {  // 406: a number beyond the range of a double
    throw ValidationError(path + ": " + tracker.prefix() + "the number " + quoted_token(error.what()) +
                          " is beyond the range of a double (about 1.8e308)");
  } catch (const json::parse_error& error) {
    const std::string inside = tracker.key_path().empty() ? "" : " (in " + tracker.key_path() + ")";
    const std::string reason = library_reason(error);
    const bool literal = reason.find("invalid literal") != std::string::npos;
    throw ValidationError(path + ": invalid JSON at byte " + std::to_string(error.byte) + inside + ": " + reason +
                          (literal ? " (NaN and Infinity are not JSON numbers)" : ""));
  } catch (const json::exception& error) {
    throw ValidationError(path + ": invalid JSON: " + library_reason(error));
  } catch (const std::ios_base::failure& error) {
    throw ValidationError(path + ": cannot be read: " + error.what());
  }
}

}  // namespace hardpack
