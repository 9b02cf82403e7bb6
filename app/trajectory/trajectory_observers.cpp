// makeTrajectoryObservers: one writer per listed format.
#include "app/trajectory/trajectory_observers.h"

#include "app/trajectory/trajectory_dump.h"
#include "app/trajectory/trajectory_vtk.h"

namespace saw {

std::vector<std::unique_ptr<RunObserver>> makeTrajectoryObservers(const Scene& scene, const std::string& outDir) {
  std::vector<std::unique_ptr<RunObserver>> out;
  for (TrajectoryFormat f : scene.output.trajectory.formats) {
    switch (f) {
      case TrajectoryFormat::Vtk: out.push_back(std::make_unique<VtkTrajectoryWriter>(scene, outDir)); break;
      case TrajectoryFormat::LammpsDump: out.push_back(std::make_unique<LammpsDumpWriter>(scene, outDir)); break;
    }
  }
  return out;
}

}  // namespace saw
