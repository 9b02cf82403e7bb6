// The trajectory for OVITO and LAMMPS: one LAMMPS text dump per frame, outDir/trajectory/
// dump.NNNNNN.sawtooth (OVITO opens the series as dump.*.sawtooth; `cat dump.*.sawtooth` makes one
// multi-frame file for LAMMPS read_dump / rerun).
//
// One file per frame, not one appended file: each frame is written under a temporary name and renamed,
// so every file is complete at any moment, and a resumed run only rewrites frames >= its progress
// (nothing to truncate in a file a viewer may hold open).
//
// Each frame, as LAMMPS `dump custom` with `dump_modify time yes` writes it:
//   ITEM: TIME                 the step's simulated time [s] (0 when the drive starts)
//   ITEM: TIMESTEP             World::steps(), settling steps included: time = steps dt - settle_time
//   ITEM: NUMBER OF ATOMS
//   ITEM: BOX BOUNDS ff ff ff  the cell in the lab frame: x [0, length] + X(t), y [0, height] + Y(t), z [0, gap]
//   ITEM: ATOMS id type x y z vx vy vz radius omegax omegay omegaz fx fy fz
// with id = bead id + 1 and type = species index + 1 (LAMMPS numbers both from 1), positions and velocities in the lab frame (container frame + the drive's
// X(t), V(t)), force as in the VTK files, SI units, beads in id order, 10 significant digits.
#pragma once

#include <string>

#include "app/trajectory/trajectory_schedule.h"
#include "sim/scene.h"

namespace saw {

class LammpsDumpWriter : public TrajectoryWriter {
 public:
  using TrajectoryWriter::TrajectoryWriter;
  std::string_view name() const override { return "lammps_dump"; }

 private:
  void prepare() override;
  void writeFrame(const World& world, long k) override;
};

// The text of one dump frame of the world's current state.
std::string lammpsDumpFrame(const World& world);

}  // namespace saw
