#include "video/ffmpeg_support.hpp"

#include <cstdarg>
#include <cstdio>
#include <mutex>

extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
}

namespace sosvr::ffmpeg {

namespace {

thread_local std::string lastError;

void recordLog(void*, int level, const char* format, va_list args) {
  if (level > AV_LOG_ERROR) return;
  char line[512];
  std::vsnprintf(line, sizeof line, format, args);
  std::string text(line);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (!text.empty()) lastError = text;
}

}  // namespace

void quietLog() {
  static std::once_flag once;
  std::call_once(once, [] { av_log_set_callback(recordLog); });
}

std::string takeLoggedError() {
  std::string out;
  out.swap(lastError);
  return out;
}

std::string errorText(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  std::string out(text);
  const std::string logged = takeLoggedError();
  if (!logged.empty() && logged != out) out += " (" + logged + ")";
  return out;
}

}  // namespace sosvr::ffmpeg
