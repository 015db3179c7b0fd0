#pragma once
// All-or-nothing output folders: files are written into a hidden sibling folder, which replaces the target in one
// rename on commit. A failure (or an exception) leaves the target as it was and removes the staging folder.
#include <filesystem>
#include <string>

namespace sosvr {

/// `<parent>/.<name><tag><random><extension>`: a hidden, unique sibling of `target` (same filesystem, so a rename
/// onto `target` is atomic).
std::filesystem::path hiddenSibling(const std::filesystem::path& target, const char* tag, const std::string& extension = "");

/// A hidden folder next to `target`, removed on destruction unless commit() moved it into place.
class StagingDirectory {
 public:
  /// Creates `<parent>/.<name>.tmp-<random>` (and the parent if needed); throws sosvr::Error on failure.
  explicit StagingDirectory(const std::filesystem::path& target);
  StagingDirectory(const StagingDirectory&) = delete;
  StagingDirectory& operator=(const StagingDirectory&) = delete;
  ~StagingDirectory();

  /// Where to write the files.
  const std::filesystem::path& path() const { return staging_; }
  /// Replaces the target with the staged folder (an existing target is moved aside first, then deleted).
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace sosvr
