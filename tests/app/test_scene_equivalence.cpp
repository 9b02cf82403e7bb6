// Whether a recorded run's scene and a planned one are the same runs across program versions
// (app/scene/scene_equivalence.h), on the resolved scene of the shipped quickstart: a key added since at its
// default keeps them the same, anything else does not, and outputs other than the series' sampling are
// not compared.
#include <gtest/gtest.h>

#include <string>

#include "app/scene/scene_equivalence.h"
#include "app/scene/scene_reader.h"

namespace saw {
namespace {

using Json = nlohmann::ordered_json;

Json quickstart(const std::vector<std::string>& sets = {}) {
  return seriesSceneJson(resolvedSceneJson(readScene(std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/quickstart.yaml", sets)));
}

TEST(SceneEquivalence, AKeyAddedSinceAtItsDefaultIsTheSameRuns) {
  const Json planned = quickstart();
  Json recorded = planned;
  // A scene written before model.normal existed: the key is missing, and its value is the default's.
  recorded["model"].erase("normal");
  const SceneComparison c = compareRecordedScene(recorded, planned);
  EXPECT_EQ(c.difference, "");
  ASSERT_EQ(c.added.size(), 1u);
  EXPECT_EQ(c.added[0], "model.normal");
  EXPECT_EQ(compareRecordedScene(planned, planned).added.size(), 0u);
}

TEST(SceneEquivalence, AKeyAddedSinceAwayFromItsDefaultOrAChangedValueIsOtherRuns) {
  const Json hooke = quickstart({"model.normal=hooke"});
  Json recorded = hooke;
  recorded["model"].erase("normal");
  EXPECT_NE(compareRecordedScene(recorded, hooke).difference.find("model.normal"), std::string::npos);
  const Json wider = quickstart({"container.gap=7 mm"});
  const SceneComparison c = compareRecordedScene(quickstart(), wider);
  EXPECT_NE(c.difference.find("container.gap"), std::string::npos) << c.difference;
  // A key the recorded scene has and the planned one lacks: not the same runs either.
  Json extra = quickstart();
  extra["model"]["retired_switch"] = true;
  EXPECT_NE(compareRecordedScene(extra, quickstart()).difference.find("model.retired_switch"), std::string::npos);
}

TEST(SceneEquivalence, OnlyTheSeriesSamplingOfTheOutputsCounts) {
  EXPECT_EQ(compareRecordedScene(quickstart(), quickstart({"output.fps=10", "output.width=640"})).difference, "");
  EXPECT_NE(compareRecordedScene(quickstart(), quickstart({"output.sample_interval=0.02 s"})).difference.find(
                "output.sample_interval"),
            std::string::npos);
  EXPECT_EQ(quickstart()["output"].size(), 2u);
}

}  // namespace
}  // namespace saw
