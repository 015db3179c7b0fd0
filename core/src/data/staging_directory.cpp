#include "sosvr/core/data/staging_directory.hpp"

#include <random>
#include <string>

#include "sosvr/core/error.hpp"

namespace sosvr {

namespace fs = std::filesystem;

namespace {

std::string randomSuffix() {
  std::random_device device;
  return std::to_string(std::uniform_int_distribution<unsigned long>(0, 0xFFFFFFFFul)(device));
}

}  // namespace

fs::path hiddenSibling(const fs::path& target, const char* tag, const std::string& extension) {
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on a chain of std::string operator+ here.
  std::string name(".");
  name.append((extension.empty() ? target.filename() : target.stem()).string()).append(tag).append(randomSuffix()).append(extension);
  return parent / name;
}

StagingDirectory::StagingDirectory(const fs::path& target) : target_(fs::absolute(target).lexically_normal()) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  std::error_code ec;
  fs::create_directories(target_.parent_path(), ec);
  if (ec) throw Error(target_.parent_path().string() + ": cannot create folder: " + ec.message());
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw Error(target_.string() + ": exists and is not a folder");
  staging_ = hiddenSibling(target_, ".tmp-");
  if (!fs::create_directory(staging_, ec) || ec)
    throw Error(staging_.string() + ": cannot create staging folder: " + (ec ? ec.message() : "already exists"));
}

StagingDirectory::~StagingDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagingDirectory::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_, ec)) {
    old = hiddenSibling(target_, ".old-");
    fs::rename(target_, old, ec);
    if (ec) throw Error(target_.string() + ": cannot replace the existing folder: " + ec.message());
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    std::error_code restore;
    if (!old.empty()) fs::rename(old, target_, restore);
    throw Error(target_.string() + ": cannot move the new folder into place: " + ec.message());
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace sosvr
