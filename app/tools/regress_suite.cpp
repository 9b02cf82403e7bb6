#include "app/tools/regress_suite.h"

#include <utility>

#include "app/scene/scene_error.h"
#include "app/scene/scene_reader.h"

namespace saw {

std::vector<std::string> caseRunOverrides(const RegressCase& c) {
  std::vector<std::string> o = c.sets;
  std::string times;
  for (std::size_t i = 0; i < c.snapshots.size(); ++i) times += (i ? ", " : "") + c.snapshots[i];
  o.push_back("output.snapshots=[" + times + "]");
  o.push_back("output.movie=false");
  o.push_back("output.render=true");
  return o;
}

namespace {

// Which suite key an override of caseRunOverrides came from, and its line.
std::pair<std::string, int> overrideOrigin(const RegressCase& c, const std::string& setArgument) {
  const std::string k = "cases[" + std::to_string(c.index) + "]";
  for (std::size_t i = 0; i < c.sets.size(); ++i) {
    if (setArgument != "--set '" + c.sets[i] + "'") continue;
    if (i < c.suiteSets) return {"set[" + std::to_string(i) + "]", c.suiteSetLine};
    return {k + ".set[" + std::to_string(i - c.suiteSets) + "]", c.setLine};
  }
  return {k + ".snapshots", c.snapshotsLine ? c.snapshotsLine : c.line};
}

}  // namespace

Scene readCaseScene(const RegressSuite& suite, const RegressCase& c) {
  try {
    return readScene(c.scenePath, caseRunOverrides(c));
  } catch (const SceneError& e) {
    // An override that the scene refuses is the suite's error: name the suite file and the key.
    if (e.file.rfind("--set", 0) != 0) throw;
    const auto [key, line] = overrideOrigin(c, e.file);
    throw SceneError(suite.path, line ? line : c.line, line ? 1 : 0, key,
                     "an override the scene " + c.sceneAsWritten + " accepts", e.found, e.what());
  }
}

}  // namespace saw
