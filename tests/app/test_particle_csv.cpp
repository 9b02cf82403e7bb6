// The particle state file (app/run/particle_csv.h): an exact round trip of random doubles, files without
// the appended columns, every rejection with its file, line, column, expected and found, and
// particlesCsv of a real World read back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "app/run/output_files.h"
#include "app/run/particle_csv.h"
#include "sim/world.h"

namespace saw {
namespace {

const std::vector<std::string> kSpecies = {"steel", "plastic"};
const std::string kHeader = "id,species,x,y,z,vx,vy,vz,wx,wy,wz,radius,species_id\n";

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The error of parsing text, which must throw.
ParticleCsvError errorOf(const std::string& text, const std::vector<std::string>& species = kSpecies) {
  try {
    parseParticleCsv(text, "state.csv", species);
  } catch (const ParticleCsvError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ParticleCsvError("", 0, 0, "", "", "");
}

TEST(ParticleCsv, RandomDoublesRoundTripBitForBit) {
  std::mt19937_64 rng(20240611);
  // Every finite double: random bit patterns, rejecting NaN and inf (they are not valid fields).
  auto anyFinite = [&] {
    while (true) {
      const std::uint64_t bits = rng();
      double v;
      std::memcpy(&v, &bits, sizeof v);
      if (std::isfinite(v)) return v;
    }
  };
  std::uniform_real_distribution<double> position(-0.1, 0.3);
  std::vector<ParticleRow> rows(500);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ParticleRow& r = rows[i];
    r.id = static_cast<int>(i * 7 + 3);
    r.speciesId = static_cast<int>(i % 2);
    r.species = kSpecies[static_cast<std::size_t>(r.speciesId)];
    for (int c = 0; c < 3; ++c) {
      r.pos[c] = i % 2 ? position(rng) : anyFinite();
      r.vel[c] = anyFinite();
      r.omega[c] = anyFinite();
    }
    r.radius = std::abs(anyFinite()) + 1e-300;
  }
  const ParticleCsv back = parseParticleCsv(particleCsvText(rows), "random.csv", kSpecies);
  ASSERT_EQ(back.rows.size(), rows.size());
  EXPECT_TRUE(back.hasRadius);
  EXPECT_TRUE(back.hasSpeciesId);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ParticleRow& a = rows[i];
    const ParticleRow& b = back.rows[i];
    EXPECT_EQ(b.line, static_cast<int>(i) + 2);
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.species, a.species);
    EXPECT_EQ(b.speciesId, a.speciesId);
    for (int c = 0; c < 3; ++c) {
      EXPECT_TRUE(sameBits(b.pos[c], a.pos[c])) << i << " " << a.pos[c] << " " << b.pos[c];
      EXPECT_TRUE(sameBits(b.vel[c], a.vel[c])) << i;
      EXPECT_TRUE(sameBits(b.omega[c], a.omega[c])) << i;
    }
    EXPECT_TRUE(sameBits(b.radius, a.radius)) << i;
  }
}

TEST(ParticleCsv, AcceptsFilesWithoutTheAppendedColumns) {
  const ParticleCsv c = parseParticleCsv(
      "id,species,x,y,z,vx,vy,vz,wx,wy,wz\r\n# a comment\n0,plastic,0.03,0.0086,0.0033,0,0,0,0,0,0\r\n\n"
      "5,1,0.04,0.01,0.0033,1e-3,0,0,0,0,-7.25\n",
      "old.csv", kSpecies);
  EXPECT_FALSE(c.hasRadius);
  EXPECT_FALSE(c.hasSpeciesId);
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_EQ(c.rows[0].speciesId, 1);
  EXPECT_EQ(c.rows[0].line, 3);
  EXPECT_EQ(c.rows[1].speciesId, 1);  // an index in the species column names species 1
  EXPECT_EQ(c.rows[1].line, 5);
  EXPECT_EQ(c.rows[1].omega[2], -7.25);
  // Without a species table names are not checked, and species_id is taken from the file.
  const ParticleCsv free = parseParticleCsv(kHeader + "0,glass,0,0,0,0,0,0,0,0,0,0.003,4\n", "free.csv");
  EXPECT_EQ(free.rows[0].species, "glass");
  EXPECT_EQ(free.rows[0].speciesId, 4);
  // Columns a later writer appends after species_id are ignored.
  EXPECT_EQ(parseParticleCsv("id,species,x,y,z,vx,vy,vz,wx,wy,wz,radius,species_id,temperature\n"
                             "0,steel,0,0,0,0,0,0,0,0,0,0.003,0,300\n",
                             "later.csv", kSpecies)
                .rows.size(),
            1u);
  // Beads far outside the cell are the caller's business, not a format error.
  EXPECT_NO_THROW(parseParticleCsv(kHeader + "0,steel,1e3,-5,0,0,0,0,0,0,0,0.003,0\n", "far.csv", kSpecies));
}

// The state's time is the t column: written when known, read back bit for bit, NaN in files without
// it; rows that disagree on it are refused, naming the line.
TEST(ParticleCsv, CarriesTheStatesTime) {
  std::vector<ParticleRow> rows(2);
  rows[0].species = "steel", rows[0].speciesId = 0, rows[0].radius = 3e-3;
  rows[1] = rows[0];
  rows[1].id = 1;
  const Real t = 4.000000000123;
  const std::string text = particleCsvText(rows, t);
  EXPECT_EQ(text.substr(0, text.find('\n')), "id,species,x,y,z,vx,vy,vz,wx,wy,wz,radius,species_id,t");
  const ParticleCsv c = parseParticleCsv(text, "timed.csv", kSpecies);
  EXPECT_TRUE(c.hasTime);
  EXPECT_TRUE(sameBits(c.time, t));
  const ParticleCsv old = parseParticleCsv(particleCsvText(rows), "untimed.csv", kSpecies);
  EXPECT_FALSE(old.hasTime);
  EXPECT_TRUE(std::isnan(old.time));
  EXPECT_EQ(old.columns.size(), 13u);
  const ParticleCsvError e = errorOf(kHeader.substr(0, kHeader.size() - 1) + ",t\n" +
                                     "0,steel,0,0,0,0,0,0,0,0,0,0.003,0,4\n1,steel,0,0,0,0,0,0,0,0,0,0.003,0,2\n");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.field, "t");
  EXPECT_EQ(e.found, "'2'");
}

TEST(ParticleCsv, RejectsMalformedContentNamingFileLineExpectedFound) {
  const std::string row0 = "0,steel,0.01,0.02,0.003,0,0,0,0,0,0,0.003,0\n";
  {
    const ParticleCsvError e = errorOf(kHeader + row0 + "1,plastic,0.01,0.02,0.0");  // cut off mid-row
    EXPECT_EQ(e.file, "state.csv");
    EXPECT_EQ(e.line, 3);
    EXPECT_NE(e.expected.find("newline"), std::string::npos) << e.what();
    EXPECT_NE(e.found.find("1,plastic,0.01"), std::string::npos) << e.what();
  }
  {
    const ParticleCsvError e = errorOf(kHeader + row0 + "1,steel,0.01,0.02,0.003,0,0,0,0,0,0\n");
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.expected, "13 fields as in the header");
    EXPECT_EQ(e.found, "11 fields");
  }
  EXPECT_EQ(errorOf(kHeader + "1,steel,0.01,0.02,0.003,0,0,0,0,0,0,0.003,0,9\n").found, "14 fields");
  {
    const ParticleCsvError e = errorOf(kHeader + "1,steel,0.01,abc,0.003,0,0,0,0,0,0,0.003,0\n");
    EXPECT_EQ(e.line, 2);
    EXPECT_EQ(e.column, 4);
    EXPECT_EQ(e.field, "y");
    EXPECT_EQ(e.expected, "a number");
    EXPECT_EQ(e.found, "'abc'");
    const std::string what = e.what();
    EXPECT_NE(what.find("state.csv:2:4"), std::string::npos) << what;
  }
  EXPECT_EQ(errorOf(kHeader + "1,steel,0.01,0.02,nan,0,0,0,0,0,0,0.003,0\n").expected, "a finite number");
  EXPECT_EQ(errorOf(kHeader + "1,steel,0.01,0.02,0,inf,0,0,0,0,0,0.003,0\n").field, "vx");
  EXPECT_EQ(errorOf(kHeader + "1,steel,0.01,0.02,0,0,0,0,0,0,-INF,0.003,0\n").field, "wz");
  EXPECT_EQ(errorOf(kHeader + "1,steel,0.01,0.02,0,0,0,0,0,0,0,0.003,0\n" + "1.5,steel,0,0,0,0,0,0,0,0,0,0.003,0\n")
                .field,
            "id");
  {
    const ParticleCsvError e = errorOf(kHeader + row0 + "2,steel,0,0,0,0,0,0,0,0,0,0.003,0\n" + row0);
    EXPECT_EQ(e.line, 4);
    EXPECT_EQ(e.field, "id");
    EXPECT_EQ(e.found, "id 0, already on line 2");
  }
  {
    const ParticleCsvError e = errorOf(kHeader + "0,glass,0,0,0,0,0,0,0,0,0,0.003,0\n");
    EXPECT_EQ(e.field, "species");
    EXPECT_EQ(e.found, "'glass'");
    EXPECT_NE(e.expected.find("steel, plastic"), std::string::npos) << e.what();
  }
  EXPECT_EQ(errorOf(kHeader + "0,plastic,0,0,0,0,0,0,0,0,0,0.003,0\n").field, "species_id");  // disagrees
  EXPECT_EQ(errorOf(kHeader + "0,steel,0,0,0,0,0,0,0,0,0,-1,0\n").field, "radius");
  EXPECT_EQ(errorOf("id,species,x,y,z\n0,steel,0,0,0\n").field, "header");
  EXPECT_EQ(errorOf("id,kind,x,y,z,vx,vy,vz,wx,wy,wz\n").field, "header");
  EXPECT_EQ(errorOf("").found, "an empty file");
  // A missing file is the same kind of error, naming the path.
  try {
    readParticleCsv("/nonexistent/particles_final.csv", kSpecies);
    ADD_FAILURE() << "no error";
  } catch (const ParticleCsvError& e) {
    EXPECT_EQ(e.file, "/nonexistent/particles_final.csv");
  }
}

TEST(ParticleCsv, WorldStateReadsBackExactly) {
  Scene s = paperDefaultScene();
  s.container.teeth = 2;
  s.container.height = 0.08;
  s.species[0].count = 6;
  s.species[1].count = 5;
  s.solver.settleTime = 0.001;
  World w(s, InitialFill::RandomLattice);
  w.advanceSteps(20);
  const std::string text = particlesCsv(w);
  EXPECT_EQ(text.rfind(kHeader.substr(0, kHeader.size() - 1) + ",t\n", 0), 0u);
  const ParticleCsv c = parseParticleCsv(text, "world.csv", {s.species[0].name, s.species[1].name});
  EXPECT_TRUE(sameBits(c.time, w.time()));  // the state's time, bit for bit
  const Particles& p = w.particles();
  ASSERT_EQ(c.rows.size(), p.size());
  for (const ParticleRow& r : c.rows) {
    std::size_t i = 0;
    while (i < p.size() && p.id[i] != r.id) ++i;
    ASSERT_LT(i, p.size());
    EXPECT_EQ(r.speciesId, p.species[i]);
    EXPECT_EQ(r.radius, p.radius[i]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(r.pos[k], p.pos[k][i]);
      EXPECT_EQ(r.vel[k], p.vel[k][i]);
      EXPECT_EQ(r.omega[k], p.omega[k][i]);
    }
  }
  for (std::size_t k = 1; k < c.rows.size(); ++k) EXPECT_LT(c.rows[k - 1].id, c.rows[k].id);  // id order
}

}  // namespace
}  // namespace saw
