// Whether a recorded run's scene and a planned one are the same runs, across program versions. A study's
// record (docs/sensitivity/points) is valid while the runs it summarises would be the same runs: same
// physics, same sampling of the series. Comparing scene hashes is too strict for that across versions:
// every scene key added later, at a default that keeps the earlier behaviour, and every change of a movie
// or picture setting changes the hash though no bead moves otherwise.
//
// The comparison is on resolved scenes (resolvedSceneJson) reduced to what decides the series: the output
// block keeps only output.sample_interval and output.exit_window (movies, pictures, trajectories, fields
// and checkpoints do not change the beads). Every value the recorded scene has must be in the planned one,
// unchanged; a key the planned scene has and the recorded one lacks must hold the default scene's value
// (paperDefaultScene, the reader's starting point) — a key added since, at the value that reproduces the
// runs made before it existed. A changed default that a scene relies on is a changed value, so it is seen.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace saw {

// The resolved scene text reduced as above, as a JSON object.
nlohmann::ordered_json seriesSceneJson(const std::string& resolvedSceneText);

struct SceneComparison {
  std::string difference;          // the first key whose value differs, with both values; empty: the same runs
  std::vector<std::string> added;  // keys the planned scene has at their defaults and the recorded one lacks
};

// recorded and planned as seriesSceneJson gives them.
SceneComparison compareRecordedScene(const nlohmann::ordered_json& recorded, const nlohmann::ordered_json& planned);

}  // namespace saw
