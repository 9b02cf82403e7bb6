// The bed's state beyond the paper's eqs. (4) and (5), as pure functions of one read-only frame
// (sim/frame_view.h), all in the container frame: vertical segregation (Delta y_cm), the signed
// separation factor, Lacey's mixing index on a grid, and per species the mean velocity, the granular
// temperature (translational and rotational), the bed height and the packing fraction of the bed.
// Formulas and references: docs/OBSERVABLES.md. Nothing here allocates per bead; the grid of the
// mixing index and the columns of the bed height are allocated once per call.
#pragma once

#include <span>

#include "sim/frame_view.h"
#include "sim/observables.h"
#include "sim/real.h"
#include "sim/sample.h"

namespace saw {

// q_signed = [(N_l - N_h)_right - (N_l - N_h)_left] / (N_right + N_left) x 100 %: eq. (4) without its
// absolute values, positive when the light beads are on the right. |q_signed| <= q, equal when the two
// halves have excesses of opposite species. NaN when there are no beads.
Real signedSeparationFactor(const HalfCounts& c);

// Lacey (1954): the light fraction p_c of each square cell of side `cell` (grid from the container
// frame's origin), sigma^2 = sum_c n_c (p_c - p)^2 / N, sigma_0^2 = p (1 - p), sigma_R^2 = p (1 - p) / n
// with n = N / (occupied cells): M = (sigma_0^2 - sigma^2) / (sigma_0^2 - sigma_R^2), 0 fully segregated,
// 1 a random mixture. Only heavy and light beads count. NaN when a species is absent or n <= 1.
struct LaceyIndex {
  Real m = Sample::kNaN;
  Real beadsPerCell = Sample::kNaN;  // n, the mean over occupied cells
};
LaceyIndex laceyMixingIndex(std::span<const Real> x, std::span<const Real> y, std::span<const int> species,
                            int heavy, int light, Real cell);

// Mean velocity and granular temperatures of the beads of one species: T = <|v - <v>|^2> / D_t and
// T_rot = <(I/m) |w - <w>|^2> / D_r with I/m = 2 r^2 / 5 (solid spheres), D_t = 3 and D_r = 3 in the
// slab, 2 and 1 in the planar model [m^2/s^2]. NaN without beads of the species or without velocities.
struct SpeciesMotion {
  int count = 0;
  Real vx = Sample::kNaN, vy = Sample::kNaN;   // [m/s]
  Real temperature = Sample::kNaN;             // translational [m^2/s^2]
  Real rotationalTemperature = Sample::kNaN;   // [m^2/s^2]
  Real yMean = Sample::kNaN;                   // y_cm of the species [m]
};
SpeciesMotion speciesMotion(const FrameView& f, int species);

// The bed profile in columns of width `column`: each column's top is max(y + r) of its beads, its
// floor the mean height of the sawtooth base over the column. bedHeight is the mean top over the
// columns holding beads (y above the base's lowest point); the bed volume is gap x sum of
// column width x (top - floor); packingFraction = sum of bead volumes / bed volume, per species alike.
struct BedProfile {
  Real height = Sample::kNaN;            // [m]
  Real packingFraction = Sample::kNaN;   // all beads
  Real packingFractionHeavy = Sample::kNaN, packingFractionLight = Sample::kNaN;
};
BedProfile bedProfile(const FrameView& f, Real column);

// Fills the sample's bed-state columns (dy_cm, q_signed, lacey_m, per-species motion, bed profile) from
// the frame; mixingCell is Lacey's cell side [m]. The half counts must be set already (sampleBed).
void sampleBedState(Sample& s, const FrameView& f, Real mixingCell);

// The mean bead diameter of the frame [m]; NaN without beads.
Real meanDiameter(const FrameView& f);

}  // namespace saw
