// The particle state file (particles_final.csv, particles_<t>.csv): the one writer and the one reader.
// Columns, a contract in this order: id,species,x,y,z,vx,vy,vz,wx,wy,wz,radius,species_id,t. Positions
// in the container frame [m], velocities relative to the container [m/s], angular velocities [rad/s],
// radius [m]; species by name, species_id its index in the scene's species list; t the simulated time
// of the state [s], the same on every row (a column rather than a comment line, so that any CSV reader
// gets it without options). Numbers are written with %.17g, so every double reads back bit for bit (a
// saved state restarts exactly). The reader also accepts files that end after wz (written before
// radius and species_id existed) or after species_id (written before t existed: time unknown, NaN),
// and ignores further columns named in the header after t. It returns plain rows; building a
// World or a renderer state from them is the caller's business (so are beads far outside the cell).
#pragma once

#include <array>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/real.h"

namespace saw {

// The contract columns in order; the reader requires the first 11 (kParticleCsvBaseColumns).
extern const std::array<const char*, 14> kParticleCsvColumns;
constexpr std::size_t kParticleCsvBaseColumns = 11;

struct ParticleRow {
  int line = 0;          // 1-based line in the file (0 for rows that were never read)
  int id = 0;
  std::string species;   // as written: a name, or (older hand-made files) an index
  int speciesId = -1;    // the species_id column, else the species' index in the given table; -1: unknown
  std::array<Real, 3> pos{}, vel{}, omega{};
  Real radius = 0;       // 0 when the file has no radius column
};

inline constexpr Real kParticleCsvNoTime = std::numeric_limits<Real>::quiet_NaN();

struct ParticleCsv {
  std::string file;                // for messages
  std::vector<std::string> columns;  // the header as read
  bool hasRadius = false, hasSpeciesId = false, hasTime = false;
  Real time = kParticleCsvNoTime;  // the t column (the same on every row); NaN without one
  std::vector<ParticleRow> rows;   // in file order
};

// A malformed particle state file, reported like a scene error: main() exits with code 2.
// what(): "FILE:LINE:COLUMN: FIELD: expected EXPECTED, found FOUND".
struct ParticleCsvError : std::runtime_error {
  std::string file;
  int line = 0;        // 1-based; 0: the whole file (missing, unreadable, empty)
  int column = 0;      // 1-based field of the row; 0: the whole line
  std::string field;   // the column's name ("vx"), "header", or empty for the whole line
  std::string expected, found;

  ParticleCsvError(std::string file, int line, int column, std::string field, std::string expected,
                   std::string found);
  static std::string format(const std::string& file, int line, int column, const std::string& field,
                            const std::string& expected, const std::string& found);
};

// speciesNames: the scene's species in index order. When given, every species must be one of them (or
// an index into them) and species_id, when present, must agree with the name; when empty, names are
// not checked and speciesId is the species_id column (or -1).
ParticleCsv parseParticleCsv(std::string_view text, const std::string& file,
                             const std::vector<std::string>& speciesNames = {});
// Reads the file; a missing or unreadable file is a ParticleCsvError too.
ParticleCsv readParticleCsv(const std::string& path, const std::vector<std::string>& speciesNames = {});

// The file's text: the header and one line per row, in the given order; t is the simulated time of
// the state [s], written as the last column when it is finite (NaN: a state of no particular time,
// such as a hand-made initial state, and no t column).
std::string particleCsvText(const std::vector<ParticleRow>& rows, Real time = kParticleCsvNoTime);

}  // namespace saw
