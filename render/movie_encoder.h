// An MP4 movie encoded in-process through libavcodec/libavformat/libswscale: H.264 (libx264, CRF,
// preset veryfast, yuv420p, so it plays everywhere) or, when libx264 is missing, MPEG-4 part 2 with a
// message through the log sink. The file is written as PATH.tmp and renamed to PATH by finish().
//
// Timing: the caller passes each frame's index k on the movie's time base, frameRate frames per movie
// second, and the frame is shown at k / frameRate; gaps repeat the previous frame. The run renderer
// samples simulated time at t_k = k / fps and sets frameRate = fps / slowMotion, so one simulated
// second lasts slowMotion movie seconds.
//
// finish() is idempotent and is also called by the destructor; a run loop that stops on SIGINT or
// SIGTERM sets a flag in the handler and calls finish() from normal context, which gives a valid file.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "render/image.h"
#include "render/render_log.h"

namespace saw {

struct MovieSettings {
  int width = 1280, height = 720;   // rounded down to even sizes (yuv420p); frames are cropped to fit
  double frameRate = 30;            // frames per movie second
  int quality = 23;                 // H.264 CRF (0 best .. 51 worst); mapped to a qscale for MPEG-4
  std::string codec = "libx264";    // encoder name; a missing libx264 falls back to mpeg4
  std::string preset = "veryfast";  // libx264 preset
};

class MovieEncoder {
 public:
  // Opens PATH.tmp and writes the header. Throws std::runtime_error naming the file on failure, IoError
  // (render/io_error.h) when the file cannot be written. addFrame() and finish() throw IoError too when
  // writing fails (a full disk): the temporary file is removed then and the encoder is closed.
  MovieEncoder(const std::string& path, const MovieSettings& settings, RenderLog log = {});
  ~MovieEncoder();
  MovieEncoder(const MovieEncoder&) = delete;
  MovieEncoder& operator=(const MovieEncoder&) = delete;

  // Encode img as frame k (k must increase; a repeated or earlier k is dropped, and reported once).
  void addFrame(const Image& img, std::int64_t k);
  // Flush, write the trailer and rename PATH.tmp to PATH. Safe to call twice; returns true when a
  // movie with at least one frame was written. A movie with no frames leaves no file.
  bool finish();
  // finish(), publishing PATH.tmp as finalPath instead of PATH (path() then returns finalPath): a
  // movie that turns out to be the first of several segments keeps one encoder and one rename.
  bool finishAs(const std::string& finalPath);
  // Close without publishing: the temporary file is removed.
  void discard();

  std::int64_t framesWritten() const;
  const std::string& codecName() const;  // "libx264" or the fallback
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace saw
