// FFmpeg's text for an error code (av_strerror), for the movie writers' messages. Internal to render/:
// include it only from files that already include the FFmpeg headers.
#pragma once

#include <string>

extern "C" {
#include <libavutil/error.h>
}

namespace saw {

inline std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace saw
