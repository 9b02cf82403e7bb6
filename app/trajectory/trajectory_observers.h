// The trajectory writers that output.trajectory.formats asks for, in the order listed (none when the
// list is empty): the one entry point the run loop calls.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/run/run_observer.h"
#include "sim/scene.h"

namespace saw {

std::vector<std::unique_ptr<RunObserver>> makeTrajectoryObservers(const Scene& scene, const std::string& outDir);

}  // namespace saw
