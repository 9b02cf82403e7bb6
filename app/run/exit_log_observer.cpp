#include "app/run/exit_log_observer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "app/run/output_files.h"
#include "sim/scene.h"
#include "sim/state_archive.h"
#include "sim/world.h"

namespace saw {
namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

// %.9g: a time to well below a step; empty for NaN.
std::string timeText(Real t) {
  if (!std::isfinite(t)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", t);
  return buf;
}

}  // namespace

bool sceneHasExits(const Scene& scene) {
  const Gate& l = scene.container.left;
  const Gate& r = scene.container.right;
  return (l.enabled && l.openTime <= scene.solver.duration) || (r.enabled && r.openTime <= scene.solver.duration);
}

ExitLogObserver::ExitLogObserver(const std::string& outDir, const Scene& scene)
    : path_(outDir + "/exits.csv"),
      interval_(scene.output.sampleInterval),
      dt_(scene.solver.dt),
      halfLength_(0.5 * scene.container.length()) {
  for (const Species& sp : scene.species) speciesNames_.push_back(sp.name);
}

Real ExitLogObserver::nextDueTime() const {
  // Samples at k * interval from t = 0, as series.csv's.
  if (s_.lastSample == -kNeverDue) return 0;
  return (std::round(s_.lastSample / interval_) + 1) * interval_;
}

void ExitLogObserver::onTime(const RunView& view) {
  const Real t = view.world.time();
  if (t < nextDueTime() - 0.5 * dt_) return;  // another observer's time: the log reads only its own
  const FrameView f = view.world.frame({});
  // The beads now, in id order.
  std::vector<std::size_t> order(f.id.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return f.id[a] < f.id[b]; });
  const bool first = s_.firstSample == -kNeverDue;
  if (first) s_.firstSample = t;
  std::vector<int> ids, species;
  std::vector<Real> inserted, xs;
  std::size_t old = 0;
  // Bead `old` of the last sample is gone: it left since, through the gate on its side.
  const auto left = [&](std::size_t o) {
    s_.rowId.push_back(s_.presentIds[o]);
    s_.rowSpecies.push_back(s_.presentSpecies[o]);
    s_.rowGate.push_back(s_.presentX[o] < halfLength_ ? 0 : 1);
    s_.rowInserted.push_back(s_.presentInserted[o]);
    s_.rowExited.push_back(t);
  };
  for (std::size_t k : order) {
    const int id = f.id[k];
    // Beads of the last sample with a smaller id than any now present are gone.
    for (; old < s_.presentIds.size() && s_.presentIds[old] < id; ++old) left(old);
    Real born = first ? kNaN : t;  // new since the last sample: an inlet bead
    if (old < s_.presentIds.size() && s_.presentIds[old] == id) born = s_.presentInserted[old++];
    ids.push_back(id);
    species.push_back(f.species[k]);
    inserted.push_back(born);
    xs.push_back(f.x[k]);
  }
  for (; old < s_.presentIds.size(); ++old) left(old);
  s_.presentIds = std::move(ids);
  s_.presentSpecies = std::move(species);
  s_.presentInserted = std::move(inserted);
  s_.presentX = std::move(xs);
  s_.lastSample = t;
}

std::vector<ExitRow> ExitLogObserver::rows() const {
  std::vector<ExitRow> out;
  for (std::size_t k = 0; k < s_.rowId.size(); ++k)
    out.push_back({s_.rowId[k], s_.rowSpecies[k], s_.rowGate[k], s_.rowInserted[k], s_.rowExited[k]});
  return out;
}

std::string ExitLogObserver::progress() const { return toArchiveBytes(s_); }

void ExitLogObserver::restore(std::string_view blob) {
  ExitLogState s = fromArchiveBytes<ExitLogState>(blob);
  const std::size_t n = s.presentIds.size(), m = s.rowId.size();
  if (s.presentInserted.size() != n || s.presentSpecies.size() != n || s.presentX.size() != n ||
      s.rowSpecies.size() != m || s.rowGate.size() != m || s.rowInserted.size() != m || s.rowExited.size() != m)
    throw std::runtime_error("exits progress: its lists differ in length");
  s_ = std::move(s);
}

void ExitLogObserver::startAt(Real t) {
  // A run from another run's checkpoint: the beads present at its first sample are its initial beads.
  s_ = ExitLogState{};
  s_.lastSample = std::round(t / interval_) * interval_ - interval_;  // so that the next due time is t's
}

void ExitLogObserver::write() const { writeFileAtomic(path_, exitsCsv(rows(), speciesNames_, s_.firstSample)); }

std::string exitsCsv(const std::vector<ExitRow>& rows, const std::vector<std::string>& speciesNames, Real firstSample) {
  std::string out = "id,species,origin,inserted_t,exit_t,gate,residence_s\n";
  for (const ExitRow& r : rows) {
    const bool inlet = std::isfinite(r.inserted);
    const std::string sp = r.species >= 0 && static_cast<std::size_t>(r.species) < speciesNames.size()
                               ? speciesNames[static_cast<std::size_t>(r.species)]
                               : std::to_string(r.species);
    out += std::to_string(r.id) + "," + sp + "," + (inlet ? "inlet" : "initial") + "," + timeText(r.inserted) + "," +
           timeText(r.exited) + "," + (r.gate == 0 ? "left" : "right") + "," +
           timeText(r.exited - (inlet ? r.inserted : firstSample)) + "\n";
  }
  return out;
}

}  // namespace saw
