#include "captured_stderr.hpp"

#include <cstdio>
#include <cstdlib>

#include <unistd.h>

namespace sosvr {

namespace {
std::mutex& captureMutex() {
  static std::mutex m;
  return m;
}
}  // namespace

CapturedStderr::CapturedStderr() : lock_(captureMutex()) {
  std::fflush(stderr);
  char name[] = "/tmp/sosvr-stderr-XXXXXX";
  file_ = ::mkstemp(name);
  if (file_ < 0) return;  // nothing captured: the library's line still reaches stderr
  ::unlink(name);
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
