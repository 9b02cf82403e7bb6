// What a writer says when a file cannot be written, and the fault-injection point that tests use to
// make any output fail on demand.
//
// Injection: the environment variable SAWTOOTH_FAIL_WRITE holds a comma-separated list of file name
// patterns (shell wildcards, e.g. "series.csv", "particles_*", "snapshot_*.png,*.svg"). Every writer of
// an output file (CSV, JSON, checkpoint, PNG, SVG, movie, trajectory frame) asks writeFailureInjected()
// with the name it publishes; on a match it fails exactly as it does when the disk is full (errno
// ENOSPC) after it has written its temporary file, so the clean-up path that a real failure takes is
// the one exercised. Unset (the normal case), nothing fails.
#pragma once

#include <string>

namespace saw {

// "No space left on device (ENOSPC)": the system's text and the errno name.
std::string describeErrno(int err);

// True when SAWTOOTH_FAIL_WRITE names path's file name (its last component, without a ".tmp" suffix).
bool writeFailureInjected(const std::string& path);

}  // namespace saw
