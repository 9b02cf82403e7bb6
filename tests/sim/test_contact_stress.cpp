// The contact stress of the coarse-grained fields (sim/coarse_grain.h, Weinhart et al. 2012) and the
// contact list it reads (sim/contact_list.h): a compressed pair under a uniform kernel gives f b / V,
// the grid integral of sigma^c is sum f (x) b, a normal force gives a symmetric tensor of trace f.b / V,
// a static column of beads carries its weight (sigma_yy = rho g (h - y)), the recorded list accounts for
// every force on every bead, and recording changes no result (state hash).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/coarse_grain.h"
#include "sim/world.h"
#include "tests/sim/sim_test_support.h"

namespace saw {
namespace {

constexpr Real kGap = 0.0075;

FrameView contactFrame(const std::vector<ContactRecord>& contacts) {
  FrameView f;
  f.contacts = contacts;
  f.contactsRecorded = true;
  return f;
}

Fields fieldsOf(const std::vector<ContactRecord>& contacts, const FieldGrid& g, Real width) {
  FieldSums s;
  s.reset(g, kGap, false);
  coarseGrain(contactFrame(contacts), width, s);
  EXPECT_EQ(s.contactFrames, 1);
  return deriveFields(s);
}

// A kernel 1000 times wider than the 0.1 m grid weighs every node alike (exp(-r^2 / 2w^2) varies by
// < 1e-7 over it), so sigma^c is f b / V at every node, V = grid area x gap (1e-6 relative).
TEST(ContactStress, CompressedPairIsForceTimesBranchOverVolume) {
  const FieldGrid g = gridOver(0.1, 0.1, 0.01);
  const Real branch = 0.0059, force = 2.5;  // a pair of 6 mm beads 0.1 mm overlapped, pushed apart
  const Fields f = fieldsOf({{0, 1, Vec3(0.05, 0.05, 0), Vec3(branch, 0, 0), Vec3(force, 0, 0)}}, g, 100.0);
  const Real volume = 0.1 * 0.1 * kGap, expected = force * branch / volume;
  for (std::size_t k = 0; k < g.nodes(); ++k) {
    EXPECT_NEAR(f.contactXx[k], expected, 1e-6 * expected);
    EXPECT_EQ(f.contactXy[k], 0);
    EXPECT_EQ(f.contactYx[k], 0);
    EXPECT_EQ(f.contactYy[k], 0);
    // No beads: the kinetic part is zero and the total is the contact part.
    EXPECT_EQ(f.totalXx[k], f.stressXx[k] + f.contactXx[k]);
  }
}

// Each contact's segment weights are normalised over the nodes it reaches, so the grid integral of
// sigma^c times the gap is sum f (x) b (the discrete form of Weinhart's int sigma^c dV = sum f_ij r_ij),
// component by component, also for a wall contact next to the grid's edge (1e-12 relative). A purely
// normal force (f parallel to b) gives sigma_xy = sigma_yx node by node; a tangential part makes them
// differ by its moment (f x b)_z.
TEST(ContactStress, IntegralIsForceTimesBranchAndNormalForcesAreSymmetric) {
  const FieldGrid g = gridOver(0.12, 0.08, 0.003);
  const Real d = 0.006, a = 0.5236;  // 30 degrees
  const Vec3 n(std::cos(a), std::sin(a), 0), t(-std::sin(a), std::cos(a), 0);
  const std::vector<ContactRecord> normal{
      {0, 1, Vec3(0.05, 0.04, 0), 0.99 * d * n, 3.0 * n},
      {2, kWallPartner, Vec3(0.002, 0.0029, 0), Vec3(0, 0.0029, 0), Vec3(0, 0.8, 0)}};  // on the floor
  std::vector<ContactRecord> sheared = normal;
  sheared[0].force += 0.4 * t;
  for (const auto& contacts : {normal, sheared}) {
    const Fields f = fieldsOf(contacts, g, 0.5 * d);
    Real sum[4] = {0, 0, 0, 0}, expected[4] = {0, 0, 0, 0};
    for (std::size_t k = 0; k < g.nodes(); ++k) {
      sum[0] += f.contactXx[k], sum[1] += f.contactXy[k], sum[2] += f.contactYx[k], sum[3] += f.contactYy[k];
    }
    for (const ContactRecord& c : contacts) {
      expected[0] += c.force.x() * c.branch.x(), expected[1] += c.force.x() * c.branch.y();
      expected[2] += c.force.y() * c.branch.x(), expected[3] += c.force.y() * c.branch.y();
    }
    for (int m = 0; m < 4; ++m) EXPECT_NEAR(sum[m] * g.cell * g.cell * kGap, expected[m], 1e-12 * 3 * d) << m;
    const Real trace = (sum[0] + sum[3]) * g.cell * g.cell * kGap, dot = contacts[0].force.dot(contacts[0].branch) + 0.8 * 0.0029;
    EXPECT_NEAR(trace, dot, 1e-12 * 3 * d);
    if (contacts[0].force == normal[0].force) {
      for (std::size_t k = 0; k < g.nodes(); ++k)
        EXPECT_NEAR(f.contactXy[k], f.contactYx[k], 1e-12 * (std::abs(f.contactXx[k]) + std::abs(f.contactYy[k])));
    } else {
      EXPECT_NEAR((sum[1] - sum[2]) * g.cell * g.cell * kGap, -0.4 * 0.99 * d, 1e-12 * 3 * d);
    }
  }
}

// A frame without a recorded contact list has no contact stress (NaN), never a silent zero.
TEST(ContactStress, FrameWithoutContactsHasNoContactStress) {
  FieldSums s;
  s.reset(gridOver(0.05, 0.05, 0.01), kGap, false);
  coarseGrain(FrameView{}, 0.005, s);
  EXPECT_EQ(s.contactFrames, 0);
  const Fields f = deriveFields(s);
  EXPECT_TRUE(std::isnan(f.contactYy[0]));
  EXPECT_TRUE(std::isnan(f.totalYy[0]));
}

// A static bed: 12 columns of 16 steel beads, frictionless, planar, over a flat floor, columns 0.1 % of
// a diameter apart (no side contacts, every force vertical), coarse-grained with a kernel of sd
// w = 0.75 d on a d/2 grid. Inside the bed the stress carries the weight above: sigma_yy(y) =
// rho_bulk g (h - y), rho_bulk = m / (s d G), h = top centre + R. "Inside": at least 6 w from the floor
// and the side walls (a bead within 3 w of the grid's edge has its kernel normalised over the nodes it
// reaches, which keeps its mass but moves weight inward, up to 6 w from the edge) and 3 w below the
// surface. Tolerance 0.3 % of rho g h (5 % of one layer's weight per area, rho g d): the Hertz overlaps
// shorten the bed by < 1e-4 d; the kernel sampled at two nodes per diameter and normalised over them
// leaves a ripple of the contacts' layer-by-layer staircase of ~2 % of a layer (0.11 % of rho g h
// measured at the worst node); the residual motion after 0.2 s of Tsuji-damped settling is checked
// below to add < 1e-3 of rho g h as kinetic stress.
TEST(ContactStress, StaticColumnCarriesItsWeight) {
  Scene s = test::flatFloorScene();
  test::removeFriction(s);
  s.model.damping = DampingMode::Tsuji;
  const Real d = s.species[test::kSteel].diameter, R = d / 2, spacing = 1.001 * d;
  const int columns = 12, layers = 16;
  s.container.teeth = 1;
  s.container.period = columns * spacing;
  s.container.height = (layers + 4) * d;
  s.output.fields.every = 0.01;  // the fields' stress: the world records contacts
  World w(s, InitialFill::Empty);
  ASSERT_TRUE(w.recordsContacts());
  for (int c = 0; c < columns; ++c)
    for (int k = 0; k < layers; ++k) w.addBead(test::kSteel, Vec3(spacing * (c + 0.5), R + k * d, s.container.gap / 2));
  // 0.2 s in every build: the column is still ringing at 0.05 s (4 % above the weight), and 192 beads for
  // 0.2 s take seconds even under the sanitizers.
  w.advanceTo(0.2);
  ASSERT_FALSE(w.aborted()) << w.abortReason();
  const FrameView f = w.frame({});
  ASSERT_TRUE(f.contactsRecorded);
  Real top = 0, maxSpeed = 0;
  for (std::size_t i = 0; i < f.y.size(); ++i) {
    top = std::max(top, f.y[i]);
    maxSpeed = std::max(maxSpeed, std::hypot(f.vx[i], f.vy[i]));
  }
  const Real m = f.mass[0], g = s.model.gravity, G = s.container.gap, h = top + R;
  const Real rho = m / (spacing * d * G), scale = rho * g * h;
  // Kinetic stress ~ rho v^2: below 1e-3 of rho g h for v < 0.03 sqrt(g h).
  EXPECT_LT(maxSpeed * maxSpeed, 1e-3 * g * h);
  FieldSums sums;
  sums.reset(gridOver(s.container.length(), s.container.height, d / 2), G, true);
  const Real width = 0.75 * d;
  coarseGrain(f, width, sums);
  const Fields fields = deriveFields(sums);
  int inside = 0;
  Real worst = 0;
  for (int j = 0; j < sums.grid.ny; ++j)
    for (int i = 0; i < sums.grid.nx; ++i) {
      const Real x = sums.grid.x(i), y = sums.grid.y(j);
      if (x < 6 * width || x > s.container.length() - 6 * width || y < 6 * width || y > h - 3 * width) continue;
      const std::size_t k = static_cast<std::size_t>(j * sums.grid.nx + i);
      ++inside;
      worst = std::max(worst, std::abs(fields.totalYy[k] - rho * g * (h - y)) / scale);
      EXPECT_NEAR(fields.totalYy[k], rho * g * (h - y), 3e-3 * scale) << "x " << x << " y " << y;
      EXPECT_NEAR(fields.totalXx[k], 0, 1e-3 * scale);
      EXPECT_NEAR(fields.totalXy[k], 0, 1e-3 * scale);
      EXPECT_NEAR(fields.totalYx[k], 0, 1e-3 * scale);
    }
  EXPECT_GT(inside, 60);
  test::record("column_stress_worst_relative", worst);
}

// A bed of 200 beads falling onto the teeth with friction (or with Mindlin springs at beads and walls):
// the recorded list accounts for every force: per bead, the forces of its records (+f as bead i, -f as
// partner j) plus its weight equal the force the solver stored (1e-9 of the largest), and it holds both
// pair and wall contacts. The same steps without recording give the same state hash.
TEST(ContactStress, RecordedContactsAccountForEveryForceAndChangeNothing) {
  for (bool springs : {false, true}) {
    Scene s = paperDefaultScene();
    s.species[test::kSteel].count = s.species[test::kPlastic].count = 100;
    s.solver.dt = 1e-5;
    s.solver.stiffnessCap = 2e7;
    s.solver.settleTime = 0;
    s.solver.seed = 12345;
    s.drive.amplitude = 0;
    if (springs) {
      s.model.tangential = TangentialLaw::Mindlin;
      s.model.wallTangential = WallTangentialLaw::Mindlin;
    }
    World plain(s, InitialFill::RandomLattice), recorded(s, InitialFill::RandomLattice);
    ASSERT_FALSE(plain.recordsContacts());
    recorded.setContactRecording(true);
    for (int k = 1; k <= 20; ++k) {
      plain.advanceTo(k * 0.003);
      recorded.advanceTo(k * 0.003);
    }
    ASSERT_FALSE(recorded.aborted()) << recorded.abortReason();
    EXPECT_EQ(plain.stateHash(), recorded.stateHash()) << "springs " << springs;
    EXPECT_FALSE(plain.frame({}).contactsRecorded);
    const FrameView f = recorded.frame({});
    ASSERT_TRUE(f.contactsRecorded);
    const Particles& p = recorded.particles();
    std::vector<Vec3> sum(p.size(), Vec3::Zero());
    std::vector<std::size_t> index(static_cast<std::size_t>(*std::max_element(p.id.begin(), p.id.end()) + 1));
    for (std::size_t i = 0; i < p.size(); ++i) index[static_cast<std::size_t>(p.id[i])] = i;
    int pairs = 0, walls = 0;
    for (const ContactRecord& c : f.contacts) {
      sum[index[static_cast<std::size_t>(c.beadId)]] += c.force;
      if (c.partnerId == kWallPartner) ++walls;
      else ++pairs, sum[index[static_cast<std::size_t>(c.partnerId)]] -= c.force;
    }
    EXPECT_GT(pairs, 10);
    EXPECT_GT(walls, 10);
    Real largest = 0;
    for (std::size_t i = 0; i < p.size(); ++i) largest = std::max(largest, sum[i].norm());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 stored(p.force[0][i], p.force[1][i], p.force[2][i]);
      const Vec3 expected = sum[i] + p.mass[i] * Vec3(0, -s.model.gravity, 0);
      EXPECT_LT((stored - expected).norm(), 1e-9 * largest) << "bead " << i << " springs " << springs;
    }
  }
}

}  // namespace
}  // namespace saw
