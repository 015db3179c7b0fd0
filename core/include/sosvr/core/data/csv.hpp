#pragma once
// The small CSV dialect of sosvr's text files (trajectories, study plans and ratings): comma-separated, a header row,
// fields trimmed of blanks, CRLF accepted, empty lines skipped. No quoting: no field of these files needs it.
#include <functional>
#include <string_view>
#include <vector>

namespace sosvr {

/// The fields of one line, each trimmed of spaces, tabs and a trailing CR.
std::vector<std::string_view> splitCsvFields(std::string_view line);

/// Calls `row(lineNumber, fields)` for every non-empty line, numbering from 1.
void forEachCsvRow(std::string_view text, const std::function<void(int, const std::vector<std::string_view>&)>& row);

}  // namespace sosvr
