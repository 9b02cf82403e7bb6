// Wall-clock time per stage of the step, for `sawtooth bench` and run.json.
#pragma once

#include <array>
#include <chrono>

namespace saw {

enum class Stage : int { Integration = 0, Neighbours, PairForces, WallForces, Boundaries, Observers, Count };
constexpr const char* kStageNames[] = {"integration", "neighbours", "forces", "walls", "boundaries", "observers"};

struct StageProfile {
  std::array<double, static_cast<int>(Stage::Count)> seconds{};
  void add(Stage s, double dt) { seconds[static_cast<int>(s)] += dt; }
  double total() const {
    double t = 0;
    for (double s : seconds) t += s;
    return t;
  }
};

// Adds the lifetime of the scope to one stage. In a threaded step only thread 0 times (active); its
// stages end at barriers, so its time is the wall time of the stage.
class StageTimer {
 public:
  StageTimer(StageProfile& p, Stage s, bool active = true) : p_(p), s_(s), active_(active) {
    if (active_) start_ = std::chrono::steady_clock::now();
  }
  ~StageTimer() {
    if (active_) p_.add(s_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  StageProfile& p_;
  Stage s_;
  bool active_;
  std::chrono::steady_clock::time_point start_;
};

// A thread's busy time within a step, without the time it waits at barriers (for BlockBalancer).
class BusyClock {
 public:
  explicit BusyClock(bool active) : active_(active) { resume(); }
  void pause() {
    if (active_) seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void resume() {
    if (active_) start_ = std::chrono::steady_clock::now();
  }
  double seconds() const { return seconds_; }

 private:
  bool active_;
  double seconds_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace saw
