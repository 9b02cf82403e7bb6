// Joining MP4 movie segments in-process through libavformat: a stream copy (no re-encode, so the
// pictures are bit for bit those of the segments) of several files written by MovieEncoder with the
// same settings into one MP4, and the extent of an MP4's video stream.
//
// Timestamps: every segment's packets carry the absolute frame index k as pts (MovieEncoder's contract),
// so the joined stream keeps each packet's pts and the frames stay at k / frameRate. The segments must
// follow each other in time (the first frame of a segment after the last of the one before).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace saw {

// Remux parts, in order, into out (written as out.tmp, renamed to out, with the index at the front).
// out may be one of the parts. Throws std::runtime_error naming the file when a part cannot be read,
// has no video stream, differs from the first part in codec, frame size or codec headers, or overlaps
// the part before it in time; out.tmp is removed then and out is left as it was.
void concatMovies(const std::vector<std::string>& parts, const std::string& out);

// The video stream of an MP4: its packet count and the presentation times of its first and last
// frames, in seconds (the frame rate is the caller's: a sample's duration in the file is a decode
// time step, which need not be one frame).
struct MovieExtent {
  std::int64_t frames = 0;
  double firstSeconds = 0, lastSeconds = 0;
};
// Throws std::runtime_error naming the file when it cannot be read or has no video stream.
MovieExtent probeMovie(const std::string& path);

}  // namespace saw
