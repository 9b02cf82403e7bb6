// The contact forces of one step, for observers that need them (the contact stress of
// sim/coarse_grain.h). Recorded only in the steps a scene asks for (World::recordsContacts: the last
// step of each advance, the step at which observers look), so a scene that needs none pays nothing.
//
// Each contact is listed once: a bead pair (i, j) with the force on i from j and the branch vector
// r_i - r_j, or a bead's wall, corner or plate contact with the force on the bead from the wall and the
// vector from the contact point on the wall to the bead's centre. Centres and branch vectors are those
// at the end of the step; forces are those of the step's last force evaluation.
#pragma once

#include <cstddef>
#include <vector>

#include "sim/real.h"

namespace saw {

constexpr int kWallPartner = -1;  // ContactRecord::partnerId of a wall, corner or plate contact

struct ContactRecord {
  int beadId = 0;                 // stable id of bead i
  int partnerId = kWallPartner;   // stable id of bead j, or kWallPartner
  Vec3 centre{0, 0, 0};           // r_i, container frame [m]
  Vec3 branch{0, 0, 0};           // r_i - r_j, or r_i - (contact point on the wall) [m]
  Vec3 force{0, 0, 0};            // on bead i from its partner [N]
};

// Up to this many wall contacts of one bead are recorded (as many as the force pass handles).
constexpr int kWallSlotsPerBead = 8;

struct WallContactSlot {
  Vec3 branch{0, 0, 0};   // bead centre minus contact point [m]
  Vec3 force{0, 0, 0};    // normal plus tangential force on the bead [N]
};

struct ContactLog {
  std::vector<ContactRecord> records;  // the step's contacts, pairs first, then walls by bead
  long step = -1;                      // the step whose forces records holds (-1: none yet)
  // Written by the force pass, per bead by the thread that owns it: the bead's wall contacts.
  std::vector<WallContactSlot> wall;   // kWallSlotsPerBead per bead
  std::vector<unsigned char> wallCount;
  // Before a recorded force evaluation: room for every bead, no wall contact yet.
  void arm(std::size_t beads) {
    wall.resize(beads * kWallSlotsPerBead);
    wallCount.assign(beads, 0);
  }
};

}  // namespace saw
