// The trajectory for ParaView: per frame, the beads as VTK XML PolyData (beads_NNNNNN.vtp) and the
// cell as a second series (container_NNNNNN.vtp), both in the lab frame; the cell in the container
// frame as a third (cell_NNNNNN.vtp), a file only at frame 0 and where a gate has opened or closed;
// each series listed with its simulated times in a .pvd collection (beads.pvd, container.pvd, cell.pvd)
// in outDir/trajectory/, with the ParaView state file sawtooth.pvsm (paraview_state.h).
//
// Beads: points at the lab-frame centres (container frame + the drive displacement X(t)), one vertex
// cell each, in id order; point arrays id, species (index into the FieldData species_names; the active
// scalars), colour (the renderer's 8-bit RGB of the species), radius, diameter, mass, velocity (lab
// frame: + V(t)), angular_velocity, force (the total force of the last evaluation: contacts, gravity
// and the drive's pseudo-force, container frame) and container_position.
// FieldData: TimeValue (the step's simulated time), species_names, container_displacement.
// Container: the sawtooth base extruded across the gap, the end walls (with the gate openings that are
// open at that time), the lid (polygons), and the front and back plates as outlines (lines); cell
// array part = WallKind (0 base, 1 end wall, 2 lid, 3 plate outline).
//
// Every file is written under a temporary name and renamed; the .pvd files are rewritten after each
// frame, so they are valid at any moment. The .pvd lists frame k at its scheduled time k every (the
// state is that of the step within dt/2 of it; the step's exact time is the file's TimeValue).
#pragma once

#include <string>

#include "app/trajectory/trajectory_schedule.h"
#include "sim/scene.h"

namespace saw {

class VtkTrajectoryWriter : public TrajectoryWriter {
 public:
  using TrajectoryWriter::TrajectoryWriter;
  std::string_view name() const override { return "vtk"; }

 private:
  void prepare() override;
  void writeFrame(const World& world, long k) override;
  void writeCollections(long frames);  // the .pvd files listing frames 0 .. frames-1
  bool startsCell(long k) const;       // frame k writes a cell_ file

  long listed_ = 0;       // frames in the entries below
  long cellInForce_ = 0;  // the cell_ file of the last listed frame
  std::string beadEntries_, containerEntries_, cellEntries_;
};

}  // namespace saw
