// TrajectorySchedule and the frame-file helpers of the trajectory writers.
#include "app/trajectory/trajectory_schedule.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <stdexcept>

#include "app/run/run_observer.h"
#include "sim/state_archive.h"
#include "sim/world.h"

namespace saw {

TrajectorySchedule::TrajectorySchedule(const Scene& scene)
    : every_(scene.output.trajectory.every),
      dt_(scene.solver.dt),
      count_(intervalTimesCount(scene.solver.duration, scene.output.trajectory.every)) {}

TrajectorySchedule::TrajectorySchedule(Real every, Real dt, Real duration)
    : every_(every), dt_(dt), count_(every > 0 ? intervalTimesCount(duration, every) : 0) {}

Real TrajectorySchedule::nextDueTime() const { return next_ < count_ ? timeOf(next_) : kNeverDue; }

TrajectoryWriter::TrajectoryWriter(const Scene& scene, const std::string& outDir)
    : scene_(scene), dir_(outDir + "/trajectory"), schedule_(scene) {}

void TrajectoryWriter::start() {
  if (started_) return;
  started_ = true;
  std::filesystem::create_directories(dir_);
  prepare();
}

void TrajectoryWriter::onTime(const RunView& view) {
  start();
  while (schedule_.due(view.world.time())) {
    writeFrame(view.world, schedule_.next());
    schedule_.advance();
  }
}

std::string TrajectorySchedule::progress() const { return toArchiveBytes(TrajectoryProgress{next_}); }

void TrajectorySchedule::restore(std::string_view blob) {
  const long k = fromArchiveBytes<TrajectoryProgress>(blob).next;
  if (k < 0 || k > count_)
    throw std::runtime_error("trajectory progress: expected a next frame in [0, " + std::to_string(count_) +
                             "], found " + std::to_string(k));
  next_ = k;
}

void TrajectorySchedule::skipTo(Real t) {
  next_ = 0;
  while (next_ < count_ && timeOf(next_) < t - 0.5 * dt_) ++next_;
}

std::string frameFileName(const std::string& prefix, long k, const std::string& suffix) {
  char digits[24];
  std::snprintf(digits, sizeof digits, "%06ld", k);
  return prefix + digits + suffix;
}

void removeFramesFrom(const std::string& dir, const std::string& prefix, const std::string& suffix, long from) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const char* first = name.data() + prefix.size();
    const char* last = name.data() + name.size() - suffix.size();
    long k = -1;
    auto [end, err] = std::from_chars(first, last, k);
    if (err == std::errc() && end == last && k >= from) stale.push_back(entry.path());
  }
  for (const fs::path& p : stale) fs::remove(p, ec);
}

std::vector<std::size_t> beadsById(const World& world) {
  const Particles& p = world.particles();
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  return order;
}

}  // namespace saw
