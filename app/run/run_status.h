// The plain values a checkpoint and run.json share: how a run ended, and the timing of each process
// of a run (the first, and each --resume or --extend after it). RunStatus's words are in the enum table
// (app/scene/enum_names.h): "running" (a periodic checkpoint only), "completed", "interrupted" (a
// signal), "aborted" (numerical) and "write_failed" (an output could not be written).
#pragma once

namespace saw {

enum class RunStatus { Running, Completed, Interrupted, Aborted, WriteFailed };

// One process of a run.
struct RunProcessRecord {
  long steps = 0;                     // steps it took
  double wallSeconds = 0;             // its wall time, settling included
  double solverSeconds = 0;           // of which in the solver's stages
  double particleStepsPerSecond = 0;  // beads at its end x its steps / its solver time
};

}  // namespace saw
