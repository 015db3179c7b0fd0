#include "sosvr/core/data/csv.hpp"

#include <algorithm>

namespace sosvr {

std::vector<std::string_view> splitCsvFields(std::string_view line) {
  std::vector<std::string_view> out;
  size_t pos = 0;
  while (true) {
    const size_t comma = line.find(',', pos);
    std::string_view f = line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r')) f.remove_suffix(1);
    out.push_back(f);
    if (comma == std::string_view::npos) return out;
    pos = comma + 1;
  }
}

void forEachCsvRow(std::string_view text, const std::function<void(int, const std::vector<std::string_view>&)>& row) {
  size_t pos = 0;
  int lineNumber = 0;
  while (pos < text.size()) {
    const size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    row(lineNumber, splitCsvFields(line));
  }
}

}  // namespace sosvr
