#pragma once
// Whole files in and out, apart from any image library: what the parsers read and what every output is written through.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

namespace sosvr {

/// Reads a whole file; throws sosvr::Error("<path>: …") when it is missing or unreadable.
std::vector<std::byte> readFileBytes(const std::filesystem::path& path);

/// Runs `write(temporaryPath)` for a hidden sibling of `path` with the same extension, then renames it over `path`:
/// a failed or interrupted write never leaves a half-written file under the real name.
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(const std::filesystem::path&)>& write);

}  // namespace sosvr
