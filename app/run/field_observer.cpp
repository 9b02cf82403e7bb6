#include "app/run/field_observer.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "app/run/field_files.h"
#include "app/run/output_files.h"
#include "app/trajectory/vtk_polydata.h"
#include "sim/world.h"

namespace saw {

Real sceneMeanDiameter(const Scene& scene) {
  Real sum = 0, plain = 0;
  long count = 0;
  for (const Species& s : scene.species) {
    sum += s.diameter * s.count;
    count += s.count;
    plain += s.diameter;
  }
  return count > 0 ? sum / count : plain / static_cast<Real>(scene.species.size());
}

FieldObserver::FieldObserver(const Scene& scene, const std::string& outDir)
    : settings_(scene.output.fields),
      gap_(scene.container.gap),
      duration_(scene.solver.duration),
      cell_(scene.output.fields.cell * sceneMeanDiameter(scene)),
      width_(scene.output.fields.width * sceneMeanDiameter(scene)),
      averageTo_(scene.output.fields.averageTo < 0 ? scene.solver.duration : scene.output.fields.averageTo),
      compress_(scene.output.trajectory.compress),
      dir_(outDir + "/fields"),
      schedule_(scene.output.fields.every, scene.solver.dt, scene.solver.duration) {
  const FieldGrid grid = gridOver(scene.container.length(), scene.container.height, cell_);
  const bool planar = scene.model.dimension == Dimension::Planar;
  mean_.reset(grid, gap_, planar);
  frame_.reset(grid, gap_, planar);
}

void FieldObserver::start() {
  if (started_) return;
  started_ = true;
  std::filesystem::create_directories(dir_);
  // Frames of an earlier or longer run beyond this run's progress would mix two runs.
  removeFramesFrom(dir_, "fields_", ".vti", schedule_.next());
  removeFramesFrom(dir_, "fields_", ".csv", schedule_.next());
}

std::string FieldObserver::describe(const std::string& when) const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s; Gaussian kernel sd %.6g m cut at 3 sd; grid %d x %d nodes, spacing %.6g m; "
                "container frame, SI units", when.c_str(), width_, mean_.grid.nx, mean_.grid.ny, cell_);
  return buf;
}

void FieldObserver::writeFrame(const RunView& view, long k) {
  const Real t = schedule_.timeOf(k);
  coarseGrain(view.world.frame(view.series), width_, frame_);
  const Fields f = deriveFields(frame_);
  char when[64];
  std::snprintf(when, sizeof when, "t = %.6g s", t);
  writeFileAtomic(dir_ + "/" + frameFileName("fields_", k, ".vti"), fieldVtiText(f, settings_.quantities, gap_, {t}, compress_));
  writeFileAtomic(dir_ + "/" + frameFileName("fields_", k, ".csv"), fieldCsvText(f, settings_.quantities, describe(when)));
  const Real halfStep = 0.5 * view.world.scene().solver.dt;
  if (t >= settings_.averageFrom - halfStep && t <= averageTo_ + halfStep) mean_.add(frame_);
}

void FieldObserver::writeCollection() const {
  std::string entries;
  for (long k = 0; k < schedule_.next(); ++k) entries += pvdEntry(schedule_.timeOf(k), frameFileName("fields_", k, ".vti"));
  writeFileAtomic(dir_ + "/fields.pvd", pvdCollection(entries));
}

void FieldObserver::writeOutline(const ContainerOutline& o) {
  // The cell's outline for the maps of `sawtooth field`: the base, the right wall, the top, the left wall.
  std::string text = "x,y\n";
  char buf[64];
  auto point = [&](Real x, Real y) {
    std::snprintf(buf, sizeof buf, "%.9g,%.9g\n", x, y);
    text += buf;
  };
  for (const Vec2& v : o.base) point(v.x(), v.y());
  point(o.length, o.height);
  point(0, o.height);
  if (!o.base.empty()) point(o.base.front().x(), o.base.front().y());
  writeFileAtomic(dir_ + "/outline.csv", text);
  outlineWritten_ = true;
}

void FieldObserver::onTime(const RunView& view) {
  start();
  if (!outlineWritten_) {
    const FrameView f = view.world.frame({});
    if (f.outline) writeOutline(*f.outline);
  }
  bool wrote = false;
  while (schedule_.due(view.world.time())) {
    writeFrame(view, schedule_.next());
    schedule_.advance();
    wrote = true;
  }
  if (wrote) writeCollection();
}

void FieldObserver::finish(const RunView&) {
  start();
  writeCollection();
  if (mean_.frames == 0) return;
  const Fields f = deriveFields(mean_);
  char when[128];
  std::snprintf(when, sizeof when, "time average of %d frames over [%.6g s, %.6g s]", mean_.frames,
                settings_.averageFrom, averageTo_);
  writeFileAtomic(dir_ + "/fields_mean.vti",
                  fieldVtiText(f, settings_.quantities, gap_, {settings_.averageFrom, averageTo_}, compress_));
  writeFileAtomic(dir_ + "/fields_mean.csv", fieldCsvText(f, settings_.quantities, describe(when)));
}

// "frame K", a newline, then the averaged sums as raw bytes: frames and the arrays of mass, volume,
// momentum and kinetic products in a fixed order, then contactFrames and the contact sums. A blob that
// ends before contactFrames (written by a build without the contact stress) restores with no contact
// frames: the mean's contact part is then over the frames after the resume.
namespace {

template <class Sums>
auto sumArrays(Sums& s) {
  std::vector<decltype(&s.kxx)> a;
  for (int g = 0; g < kFieldGroups; ++g) a.insert(a.end(), {&s.mass[g], &s.volume[g], &s.px[g], &s.py[g]});
  a.insert(a.end(), {&s.kxx, &s.kxy, &s.kyy, &s.kzz});
  return a;
}

template <class Sums>
auto contactArrays(Sums& s) {
  return std::vector<decltype(&s.cxx)>{&s.cxx, &s.cxy, &s.cyx, &s.cyy};
}

template <class Arrays>
std::size_t bytesOf(const Arrays& arrays) {
  std::size_t n = 0;
  for (const auto* v : arrays) n += v->size() * sizeof(Real);
  return n;
}

}  // namespace

std::string FieldObserver::progress() const {
  std::string blob = schedule_.progress() + "\n";
  auto append = [&](const void* p, std::size_t n) { blob.append(static_cast<const char*>(p), n); };
  append(&mean_.frames, sizeof mean_.frames);
  for (const std::vector<Real>* v : sumArrays(mean_)) append(v->data(), v->size() * sizeof(Real));
  append(&mean_.contactFrames, sizeof mean_.contactFrames);
  for (const std::vector<Real>* v : contactArrays(mean_)) append(v->data(), v->size() * sizeof(Real));
  return blob;
}

void FieldObserver::restore(std::string_view blob) {
  const std::size_t eol = blob.find('\n');
  if (eol == std::string_view::npos) throw std::runtime_error("field progress: no frame line");
  schedule_.restore(blob.substr(0, eol));
  std::string_view rest = blob.substr(eol + 1);
  const auto arrays = sumArrays(mean_);
  const auto contact = contactArrays(mean_);
  const std::size_t kinetic = sizeof mean_.frames + bytesOf(arrays);
  const std::size_t full = kinetic + sizeof mean_.contactFrames + bytesOf(contact);
  if (rest.size() != full && rest.size() != kinetic)
    throw std::runtime_error("field progress: " + std::to_string(rest.size()) + " bytes of sums, expected " +
                             std::to_string(full) + " (another grid)");
  std::size_t at = 0;
  auto take = [&](void* p, std::size_t n) {
    std::memcpy(p, rest.data() + at, n);
    at += n;
  };
  take(&mean_.frames, sizeof mean_.frames);
  for (std::vector<Real>* v : arrays) take(v->data(), v->size() * sizeof(Real));
  if (rest.size() == kinetic) return;  // no contact sums: the mean keeps none
  take(&mean_.contactFrames, sizeof mean_.contactFrames);
  for (std::vector<Real>* v : contact) take(v->data(), v->size() * sizeof(Real));
}

}  // namespace saw
