#include "interop/dump_items.hpp"

namespace hardpack {

std::optional<std::vector<std::string>> next_dump_item(TextLines& lines) {
  constexpr std::string_view item_prefix = "ITEM:";
  while (lines.next()) {
    const std::string_view line = lines.line();
    if (split_fields(line).empty()) continue;
    if (!line.starts_with(item_prefix)) lines.fail("expected an 'ITEM:' line, got '" + std::string(line.substr(0, 40)) + "'");
    const auto fields = split_fields(line.substr(item_prefix.size()));
    std::vector<std::string> words(fields.begin(), fields.end());
    if (!words.empty() && (words[0] == "UNITS" || words[0] == "TIME")) {
      lines.require_next("the value of ITEM: " + words[0]);
      continue;
    }
    return words;
  }
  return std::nullopt;
}

std::uint64_t dump_item_count(TextLines& lines, const std::string& what) {
  lines.require_next(what);
  const auto fields = split_fields(lines.line());
  if (fields.size() != 1) lines.fail("expected " + what + " alone on the line");
  return lines.to_count(fields[0], what);
}

}  // namespace hardpack
