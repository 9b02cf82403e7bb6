// One row of series.csv: the observables of the run at one sample time (paper eqs. 4 and 5).
#pragma once

#include <limits>

#include "sim/real.h"

namespace saw {

struct Sample {
  static constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();
  Real t = 0;                  // simulated time since the drive started [s]
  Real q = kNaN;               // eq. (4) over the container halves [%]; NaN when empty
  Real qExit = kNaN;           // eq. (4) over all beads that left through the gates [%]
  Real qExitWindow = kNaN;     // the same over beads that left within the last exitWindow seconds [%]
  Real dxCm = kNaN;            // eq. (5): x_cm,light - x_cm,heavy [m]
  int nLeftHeavy = 0, nLeftLight = 0, nRightHeavy = 0, nRightLight = 0;  // inside, per half
  int exitedLeftHeavy = 0, exitedLeftLight = 0, exitedRightHeavy = 0, exitedRightLight = 0;
  int inserted = 0;            // beads the inlet has added so far
  int nBeads = 0;
  Real kineticEnergy = 0;      // lab frame, translation + rotation [J]
  Real maxOverlapOverD = 0;    // largest overlap / d over all contacts in the last interval
  Real minStepsPerCollision = kNaN;  // smallest t_c(v_impact)/dt over contacts begun in the interval
  Real energyResidual = kNaN;  // [E(t)-E(0)] - W + D, relative to |W| + D (docs/MODEL.md §2.5)
  Real containerX = 0;         // container displacement in the lab frame [m]
  Real containerY = 0;
  // The bed's state (sim/bed_observables.h, docs/OBSERVABLES.md), container frame.
  Real dyCm = kNaN;            // y_cm,light - y_cm,heavy [m]
  Real qSigned = kNaN;         // eq. (4) without absolute values: > 0 with the light beads on the right [%]
  Real laceyM = kNaN;          // Lacey's mixing index over cells of output.mixing_cell
  Real laceyBeadsPerCell = kNaN;  // its n: beads per occupied cell
  Real yCmHeavy = kNaN, yCmLight = kNaN;  // [m]
  Real vxHeavy = kNaN, vyHeavy = kNaN, vxLight = kNaN, vyLight = kNaN;  // species mean velocity [m/s]
  Real temperatureHeavy = kNaN, temperatureLight = kNaN;        // translational [m^2/s^2]
  Real rotTemperatureHeavy = kNaN, rotTemperatureLight = kNaN;  // rotational [m^2/s^2]
  Real bedHeight = kNaN;       // [m]
  Real packingFractionBed = kNaN, packingFractionHeavy = kNaN, packingFractionLight = kNaN;
  // Beads per second through each gate over the last output.exit_window (shorter before t = exit_window).
  Real exitRateLeftHeavy = kNaN, exitRateLeftLight = kNaN, exitRateRightHeavy = kNaN, exitRateRightLight = kNaN;
};

}  // namespace saw
