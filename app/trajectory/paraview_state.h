// The ParaView state file (sawtooth.pvsm) written beside beads.pvd: opened with `paraview --state`
// (or File → Load State), it shows the run in the container frame as our renderer draws it — every
// bead a sphere of its diameter in its species' colour (the trajectory's colour array, drawn as RGB),
// the cell from cell.pvd in the walls' colour, on the scene's background, the camera square on the
// cell — with the animation over the frames' simulated times.
//
// The file holds only the proxies and properties this view needs (ParaView fills every other property
// with its default), in ParaView 5.11's XML state format; the data files are named by absolute path,
// as ParaView's own state files name them.
#pragma once

#include <string>

#include "sim/scene.h"

namespace saw {

// The text of the state file for the trajectory folder `folder` (an absolute path) of `scene`, whose
// frames run from t = 0 to lastFrameTime [s].
std::string paraviewState(const Scene& scene, const std::string& folder, Real lastFrameTime);

}  // namespace saw
