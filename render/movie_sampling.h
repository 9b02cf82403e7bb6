// How a movie samples the drive: output.fps and output.slow_motion with 'auto' (0) resolved. Frames
// taken at t_k = k / fps see the drive at the phases 2 pi f k / fps, so an fps that divides 2 f sees
// only 0 and pi and the cell seems to jump between two positions. 'auto' therefore takes at least 8
// frames per drive period (fps = max(30 Hz, 8 f)) and plays them back at 30 frames per second (slow
// motion fps / 30 Hz): the whole cycle of the drive, slowed down. An explicit fps with an auto slow
// motion plays in real time (slow motion 1). The scene reader writes the resolved numbers into the
// scene; the renderer resolves again for scenes built in code.
#pragma once

#include <algorithm>

#include "sim/scene.h"

namespace saw {

inline constexpr Real kMoviePlaybackFps = 30;
inline constexpr Real kMovieFramesPerDrivePeriod = 8;

inline Real movieFrameRate(const Scene& s) {
  if (s.output.fps > 0) return s.output.fps;
  return std::max(kMoviePlaybackFps, kMovieFramesPerDrivePeriod * s.drive.frequency);
}

inline Real movieSlowMotion(const Scene& s) {
  if (s.output.slowMotion > 0) return s.output.slowMotion;
  return s.output.fps > 0 ? 1 : movieFrameRate(s) / kMoviePlaybackFps;
}

}  // namespace saw
