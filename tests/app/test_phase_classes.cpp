// The phase maps' segregation states (app/tools/phase_classes.h): each rule gives each of its three
// verdicts on synthetic seeds, and the text a map's table shows for them. With 3 seeds the 95 % interval
// is mean ± t(0.975, 2) SD/√3 = mean ± 2.48 SD (t = 4.303), which the samples' comments work out.
#include <gtest/gtest.h>

#include "app/tools/phase_classes.h"

namespace saw {
namespace {

// q 80 ± 2.48 (SD 1) above 50; Δx_cm −190 ± 12.4 mm (SD 5), |.| above 100; Δy_cm 2 ± 2.48 (SD 1) below 10.
const PhaseCell kSeparated{{80, 81, 79}, {-190, -195, -185}, {2, 3, 1}};

TEST(PhaseClasses, SeparatesGivesEachVerdict) {
  EXPECT_EQ(classifyCell(kSeparated).separates, Verdict::agrees);
  // Plastic to the right instead: the same test on the other side of zero.
  EXPECT_EQ(classifyCell({{80, 81, 79}, {190, 195, 185}, {2, 3, 1}}).separates, Verdict::agrees);
  // q 11 ± 2.48: wholly below 50, whatever Δx does.
  EXPECT_EQ(classifyCell({{10, 12, 11}, {-190, -195, -185}, {2, 3, 1}}).separates, Verdict::disagrees);
  // Δx_cm −20 ± 12.4 mm: wholly short of 100 mm though q separates.
  EXPECT_EQ(classifyCell({{80, 81, 79}, {-20, -25, -15}, {2, 3, 1}}).separates, Verdict::disagrees);
  // q 50 ± 24.8 (SD 10): straddles 50.
  EXPECT_EQ(classifyCell({{40, 60, 50}, {-190, -195, -185}, {2, 3, 1}}).separates, Verdict::inconclusive);
}

TEST(PhaseClasses, LayeredGivesEachVerdict) {
  EXPECT_EQ(classifyCell({{30, 31, 29}, {60, 65, 55}, {20, 22, 18}}).layered, Verdict::agrees);    // 20 ± 4.97
  EXPECT_EQ(classifyCell(kSeparated).layered, Verdict::disagrees);                                // 2 ± 2.48
  EXPECT_EQ(classifyCell({{30, 31, 29}, {60, 65, 55}, {5, 15, 10}}).layered, Verdict::inconclusive);  // 10 ± 12.4
}

TEST(PhaseClasses, OneSeedHasNoIntervalAndSaysSo) {
  const PhaseCell one{{80}, {-190}, {20}};
  const PhaseVerdicts v = classifyCell(one);
  EXPECT_EQ(v.separates, Verdict::not_measured);
  EXPECT_EQ(v.layered, Verdict::not_measured);
  EXPECT_EQ(v.seeds, 1);
  EXPECT_EQ(phaseStateText(one, v), "one seed: separates and layered");
  EXPECT_EQ(phaseStateText({}, classifyCell({})), "(no run)");
}

TEST(PhaseClasses, TheStateTextNamesWhatIsDecidedAndWhatIsNot) {
  const auto text = [](const PhaseCell& c) { return phaseStateText(c, classifyCell(c)); };
  EXPECT_EQ(text(kSeparated), "separates");
  EXPECT_EQ(text({{30, 31, 29}, {60, 65, 55}, {20, 22, 18}}), "layered");
  EXPECT_EQ(text({{10, 12, 11}, {5, 6, 4}, {2, 3, 1}}), "neither");
  EXPECT_EQ(text({{80, 81, 79}, {-190, -195, -185}, {20, 22, 18}}), "separates and layered");
  EXPECT_EQ(text({{40, 60, 50}, {-190, -195, -185}, {2, 3, 1}}), "undecided: separates?");
  EXPECT_EQ(text({{80, 81, 79}, {-190, -195, -185}, {5, 15, 10}}), "undecided: layered? (separates)");
}

}  // namespace
}  // namespace saw
