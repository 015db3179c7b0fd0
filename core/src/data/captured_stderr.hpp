#pragma once
// Libraries under OpenImageIO print their own complaints on stderr (libpng: "libpng error: IDAT: Read error"). While a
// CapturedStderr lives, file descriptor 2 goes to an in-memory file, so that a failure can be reported as one line
// that includes what the library said, and nothing else reaches the terminal. Captures are serialized process-wide;
// what was captured is written back to stderr unless take() claimed it (core-private).
#include <mutex>
#include <string>

namespace sosvr {

class CapturedStderr {
 public:
  CapturedStderr();
  ~CapturedStderr();
  CapturedStderr(const CapturedStderr&) = delete;
  CapturedStderr& operator=(const CapturedStderr&) = delete;

  /// Restores stderr and returns what was printed meanwhile, which is then not written back.
  std::string take();

 private:
  void restore();
  std::unique_lock<std::mutex> lock_;
  int saved_ = -1;
  int file_ = -1;
  std::string taken_;
  bool restored_ = false;
};

}  // namespace sosvr
