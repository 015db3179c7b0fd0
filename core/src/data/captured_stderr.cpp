#include "data/captured_stderr.hpp"

#include <cstdio>
#include <cstdlib>

#include <sys/mman.h>
#include <unistd.h>

namespace sosvr {

namespace {
std::mutex& captureMutex() {
  static std::mutex m;
  return m;
}

// An anonymous in-memory file: no file system is touched (Android has no /tmp), and each decode is spared creating
// and unlinking a file (a fifth of fuzz_image's time was the kernel doing that). A temporary file where memfd is
// missing (Linux before 3.17).
int openCaptureFile() {
  const int memory = ::memfd_create("sosvr-stderr", MFD_CLOEXEC);
  if (memory >= 0) return memory;
  char name[] = "/tmp/sosvr-stderr-XXXXXX";
  const int file = ::mkstemp(name);
  if (file >= 0) ::unlink(name);
  return file;
}
}  // namespace

CapturedStderr::CapturedStderr() : lock_(captureMutex()) {
  std::fflush(stderr);
  file_ = openCaptureFile();
  if (file_ < 0) return;  // nothing captured: the library's line still reaches stderr
  saved_ = ::dup(STDERR_FILENO);
  if (saved_ < 0 || ::dup2(file_, STDERR_FILENO) < 0) {
    if (saved_ >= 0) ::close(saved_);
    ::close(file_);
    saved_ = file_ = -1;
  }
}

void CapturedStderr::restore() {
  if (restored_) return;
  restored_ = true;
  if (saved_ < 0) return;
  std::fflush(stderr);
  ::dup2(saved_, STDERR_FILENO);
  ::close(saved_);
  std::string text;
  if (::lseek(file_, 0, SEEK_SET) == 0) {
    char buffer[4096];
    ssize_t n;
    while ((n = ::read(file_, buffer, sizeof buffer)) > 0 && text.size() < 65536) text.append(buffer, static_cast<size_t>(n));
  }
  ::close(file_);
  taken_ = text;
}

std::string CapturedStderr::take() {
  restore();
  std::string text;
  text.swap(taken_);
  return text;
}

CapturedStderr::~CapturedStderr() {
  restore();
  if (!taken_.empty()) {  // not claimed: hand it back
    std::fwrite(taken_.data(), 1, taken_.size(), stderr);
    std::fflush(stderr);
  }
}

}  // namespace sosvr
