// FFmpeg's text for an error code, for the movie writers' messages. Internal to render/: include it only
// from files that already include the FFmpeg headers.
#pragma once

#include <string>

extern "C" {
#include <libavutil/error.h>
}

#include "render/write_faults.h"  // describeErrno

namespace saw {

inline std::string avError(int code) {
  // libav's errors of system calls are negated errno values: say them as every writer does.
  if (code < 0 && -code < 4096) return describeErrno(-code);
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace saw
