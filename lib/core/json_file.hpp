#pragma once
// Every JSON file hardpack reads (scene, packing, checkpoint, enumeration result) is read by
// load_json, so that all of them follow one rule. Rejected, with a ValidationError that starts with
// the file name and names the key path where there is one ("particles.count"):
//   - a file that cannot be read (the system's reason), or text that is not JSON (the byte);
//   - a number beyond the range of a double (1e400), which the JSON library cannot represent;
//   - a key given twice in one object (the JSON library would keep the last one silently);
//   - nesting deeper than json_max_depth arrays and objects (deeper documents would exhaust the
//     stack of the code that walks them; hardpack's own files nest at most 8 deep).
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace hardpack {

inline constexpr std::size_t json_max_depth = 64;

nlohmann::json load_json(const std::string& path);

}  // namespace hardpack
