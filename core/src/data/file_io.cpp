#include "sosvr/core/data/file_io.hpp"

#include <algorithm>
#include <fstream>

#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr {

std::vector<std::byte> readFileBytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw Error(path.string() + ": file not found");
  if (std::filesystem::is_directory(path, ec)) throw Error(path.string() + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path.string() + ": cannot open for reading");
  const std::streamsize size = in.tellg();
  std::vector<std::byte> bytes(static_cast<size_t>(std::max<std::streamsize>(size, 0)));
  in.seekg(0);
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) throw Error(path.string() + ": read failed");
  return bytes;
}

void writeFileAtomically(const std::filesystem::path& path, const std::function<void(const std::filesystem::path&)>& write) {
  const std::filesystem::path temporary = hiddenSibling(path, ".partial-", path.extension().string());
  try {
    write(temporary);
    std::filesystem::rename(temporary, path);
  } catch (const std::filesystem::filesystem_error& e) {
    std::error_code ec;
    std::filesystem::remove(temporary, ec);
    throw Error(path.string() + ": cannot write: " + e.code().message());
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(temporary, ec);
    throw;
  }
}

}  // namespace sosvr
