// A coarse-grained field file (RUN_DIR/fields/*.csv, written by output.fields) read back as a grid, and
// the node-wise mean of several runs' files (the seeds of one setting) that `sawtooth field` draws, and
// what a map of each quantity draws.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "render/series_table.h"

namespace saw {

struct FieldTable {
  SeriesTable table;                                // one row per node, x fastest
  int nx = 0, ny = 0;                               // nodes along x and y
  double cell = 0;                                  // the node spacing [m]
  std::vector<std::pair<double, double>> outline;   // the container outline (fields/outline.csv) [m]
};

// A column by name; throws std::runtime_error naming the file when the scene did not write it.
const std::vector<double>& fieldColumn(const FieldTable& f, const std::string& name);

// RUN_DIR/fields/FILE and RUN_DIR/fields/outline.csv; throws std::runtime_error "PATH: reason".
FieldTable readFieldTable(const std::string& runDir, const std::string& file);

// The column whose value weights a column in a mean over runs: the density for velocities and the
// temperature (they are per-mass averages, as the coarse-graining averages beads by their mass), the
// species' packing fraction for its own velocity (one density per species), "" (a plain mean) for
// packing fractions, densities, concentrations and stresses.
std::string fieldWeightColumn(const std::string& column);

// The node-wise mean of the runs' FILE: a weighted mean by fieldWeightColumn, over the runs where the
// value is finite and its weight positive (NaN where none is). Every run must have the first run's grid
// and columns, else std::runtime_error names the run that differs.
FieldTable meanFieldTable(const std::vector<std::string>& runDirs, const std::string& file);

// What a map of one quantity draws: the column (none for speed, |V| from vx and vy), its scale to the
// colour bar's unit, the bar's label with that unit (PLplot text escapes), and whether arrows are drawn.
// An unknown name is drawn as its own column, labelled by its name.
struct FieldMapQuantity {
  std::string column, label;
  double scale = 1;
  bool speed = false, arrows = false;
};
FieldMapQuantity fieldMapQuantity(const std::string& quantity);

}  // namespace saw
