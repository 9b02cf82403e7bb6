// Running the cases of a regression suite (app/scene/regress_suite_reader.h reads the file): the --set
// overrides of a case's run, and its scene.
#pragma once

#include <string>
#include <vector>

#include "app/scene/regress_suite_reader.h"
#include "sim/scene.h"

namespace saw {

// The --set overrides that make a run of the case: the case's sets, its snapshot times, no movie.
std::vector<std::string> caseRunOverrides(const RegressCase& c);
// The case's scene with those overrides. Throws SceneError: an override the scene refuses names the
// suite file, the line and the key it came from (set[j], cases[i].set[j], cases[i].snapshots).
Scene readCaseScene(const RegressSuite& suite, const RegressCase& c);

}  // namespace saw
