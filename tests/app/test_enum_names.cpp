// The enum word tables: each complete and one-to-one, parse() the inverse of nameOf(), and every word
// read by the scene reader, written back by resolvedSceneJson and listed in the reader's error message.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "app/scene/enum_names.h"
#include "app/scene/scene_reader.h"

namespace saw {
namespace {

// every: all enumerators of E, listed by hand, so that an enumerator missing from its table fails here.
template <class E>
void expectWords(const std::vector<E>& every, const std::string& section, const std::string& key,
                 const std::function<E(const Scene&)>& field, const std::set<E>& refusedByTheFinalCheck = {}) {
  SCOPED_TRACE(section + "." + key);
  EXPECT_EQ(EnumNames<E>::table.size(), every.size());
  std::set<std::string> words;
  for (E e : every) {
    const std::string w = nameOf(e);
    EXPECT_NE(w, "?");
    EXPECT_TRUE(words.insert(w).second) << "word '" << w << "' twice";
    ASSERT_TRUE(parse<E>(w).has_value()) << w;
    EXPECT_EQ(*parse<E>(w), e) << w;
    if (refusedByTheFinalCheck.count(e)) continue;
    // The reader takes the word, and the resolved scene writes it back.
    const Scene s = readSceneFromString("name: t\n" + section + ":\n  " + key + ": " + w + "\n", "t.yaml");
    EXPECT_EQ(field(s), e) << w;
    EXPECT_NE(resolvedSceneJson(s).find("\"" + key + "\": \"" + w + "\""), std::string::npos) << w;
  }
  EXPECT_FALSE(parse<E>("").has_value());
  EXPECT_FALSE(parse<E>(std::string(nameOf(every[0])) + "x").has_value());
  // A wrong word: the reader lists the table's words in table order.
  try {
    readSceneFromString("name: t\n" + section + ":\n  " + key + ": nonsense\n", "t.yaml");
    ADD_FAILURE() << "'nonsense' was accepted";
  } catch (const SceneError& err) {
    const std::string expected = "one of " + wordList(wordsOf<E>());
    EXPECT_NE(std::string(err.what()).find(expected), std::string::npos) << err.what();
  }
}

TEST(EnumNames, EveryTableIsCompleteAndMatchesTheReader) {
  expectWords<ToothOrientation>({ToothOrientation::SteepLeft, ToothOrientation::SteepRight}, "container",
                                "orientation", [](const Scene& s) { return s.container.orientation; });
  expectWords<RestitutionMixing>({RestitutionMixing::Geometric, RestitutionMixing::Arithmetic, RestitutionMixing::Min},
                                 "friction", "restitution_mixing", [](const Scene& s) { return s.friction.mixing; });
  expectWords<DriveDirection>({DriveDirection::Horizontal, DriveDirection::Vertical}, "drive", "direction",
                              [](const Scene& s) { return s.drive.direction; });
  expectWords<Dimension>({Dimension::Slab, Dimension::Planar}, "model", "dimension",
                         [](const Scene& s) { return s.model.dimension; });
  expectWords<DampingMode>({DampingMode::PaperLiteral, DampingMode::PaperCalibrated, DampingMode::Tsuji,
                            DampingMode::Liggghts},
                           "model", "damping", [](const Scene& s) { return s.model.damping; });
  expectWords<NormalLaw>({NormalLaw::Hertz, NormalLaw::Hooke}, "model", "normal",
                         [](const Scene& s) { return s.model.normal; });
  // cundall_strack is the Hooke law's spring: alone (normal: hertz) the final check refuses it
  // (test_scene_keys.cpp).
  expectWords<TangentialLaw>({TangentialLaw::HaffWerner, TangentialLaw::Mindlin, TangentialLaw::CundallStrack}, "model",
                             "tangential", [](const Scene& s) { return s.model.tangential; },
                             {TangentialLaw::CundallStrack});
  expectWords<WallTangentialLaw>({WallTangentialLaw::Kondic, WallTangentialLaw::Mindlin, WallTangentialLaw::CundallStrack},
                                 "model", "wall_tangential", [](const Scene& s) { return s.model.wallTangential; },
                                 {WallTangentialLaw::CundallStrack});
  expectWords<RollingLaw>({RollingLaw::None, RollingLaw::ConstantTorque, RollingLaw::Epsd2}, "model", "rolling",
                          [](const Scene& s) { return s.model.rolling; });
  expectWords<KnReading>({KnReading::Hertz, KnReading::LiteralOcr}, "model", "kn_reading",
                         [](const Scene& s) { return s.model.knReading; });
  expectWords<Integrator>({Integrator::Gear5, Integrator::Verlet}, "solver", "integrator",
                          [](const Scene& s) { return s.solver.integrator; });
}

// output.inset.corner sits one map deeper than expectWords reaches, so its table is checked here.
TEST(EnumNames, InsetCornerTableIsCompleteAndMatchesTheReader) {
  const std::vector<Output::Corner> every = {Output::Corner::TopLeft, Output::Corner::TopRight,
                                             Output::Corner::BottomLeft, Output::Corner::BottomRight};
  EXPECT_EQ(EnumNames<Output::Corner>::table.size(), every.size());
  std::set<std::string> words;
  for (Output::Corner c : every) {
    const std::string w = nameOf(c);
    SCOPED_TRACE(w);
    EXPECT_NE(w, "?");
    EXPECT_TRUE(words.insert(w).second);
    EXPECT_EQ(parse<Output::Corner>(w), c);
    const Scene s = readSceneFromString("name: t\noutput:\n  inset: {corner: " + w + "}\n", "t.yaml");
    EXPECT_EQ(s.output.insetCorner, c);
    EXPECT_NE(resolvedSceneJson(s).find("\"corner\": \"" + w + "\""), std::string::npos);
  }
  try {
    readSceneFromString("name: t\noutput:\n  inset: {corner: middle}\n", "t.yaml");
    ADD_FAILURE() << "'middle' was accepted";
  } catch (const SceneError& err) {
    EXPECT_NE(std::string(err.what()).find("one of " + wordList(wordsOf<Output::Corner>())), std::string::npos)
        << err.what();
  }
}

// output.trajectory.formats is a list of words, so its table is checked here.
TEST(EnumNames, TrajectoryFormatTableIsCompleteAndMatchesTheReader) {
  const std::vector<TrajectoryFormat> every = {TrajectoryFormat::Vtk, TrajectoryFormat::LammpsDump};
  EXPECT_EQ(EnumNames<TrajectoryFormat>::table.size(), every.size());
  std::set<std::string> words;
  for (TrajectoryFormat f : every) {
    const std::string w = nameOf(f);
    SCOPED_TRACE(w);
    EXPECT_NE(w, "?");
    EXPECT_TRUE(words.insert(w).second);
    EXPECT_EQ(parse<TrajectoryFormat>(w), f);
    const Scene s = readSceneFromString("name: t\noutput:\n  trajectory: {formats: [" + w + "]}\n", "t.yaml");
    ASSERT_EQ(s.output.trajectory.formats.size(), 1u);
    EXPECT_EQ(s.output.trajectory.formats[0], f);
    EXPECT_NE(resolvedSceneJson(s).find("\"formats\": [\"" + w + "\"]"), std::string::npos);
  }
  try {
    readSceneFromString("name: t\noutput:\n  trajectory: {formats: [xyz]}\n", "t.yaml");
    ADD_FAILURE() << "'xyz' was accepted";
  } catch (const SceneError& err) {
    EXPECT_NE(std::string(err.what()).find(wordList(wordsOf<TrajectoryFormat>())), std::string::npos) << err.what();
  }
}

TEST(EnumNames, VerdictTableIsCompleteAndOneToOne) {
  const std::vector<Verdict> every = {Verdict::agrees, Verdict::disagrees, Verdict::inconclusive, Verdict::not_measured};
  EXPECT_EQ(EnumNames<Verdict>::table.size(), every.size());
  std::set<std::string> words;
  for (Verdict v : every) {
    const std::string w = nameOf(v);
    EXPECT_NE(w, "?");
    EXPECT_TRUE(words.insert(w).second) << w;
    EXPECT_EQ(parse<Verdict>(w), v) << w;
  }
  EXPECT_FALSE(parse<Verdict>("agree").has_value());
}

// A study's point without a claim's runs: the report writes the word in place of a verdict, one no verdict has.
TEST(EnumNames, ClaimRunsTableIsCompleteAndApartFromTheVerdicts) {
  const std::vector<ClaimRuns> every = {ClaimRuns::complete, ClaimRuns::missing, ClaimRuns::not_run};
  EXPECT_EQ(EnumNames<ClaimRuns>::table.size(), every.size());
  std::set<std::string> words;
  for (ClaimRuns r : every) {
    const std::string w = nameOf(r);
    EXPECT_NE(w, "?");
    EXPECT_TRUE(words.insert(w).second) << w;
    EXPECT_EQ(parse<ClaimRuns>(w), r) << w;
    EXPECT_FALSE(parse<Verdict>(w).has_value()) << w;
  }
  EXPECT_EQ(std::string(nameOf(ClaimRuns::not_run)), "not run");
}

// output.fields.quantities is a list of words too.
TEST(EnumNames, FieldQuantityTableIsCompleteAndMatchesTheReader) {
  const std::vector<FieldQuantity> every = {FieldQuantity::PackingFraction, FieldQuantity::Concentration,
                                            FieldQuantity::Velocity, FieldQuantity::GranularTemperature,
                                            FieldQuantity::Stress};
  EXPECT_EQ(EnumNames<FieldQuantity>::table.size(), every.size());
  std::set<std::string> words;
  for (FieldQuantity q : every) {
    const std::string w = nameOf(q);
    SCOPED_TRACE(w);
    EXPECT_NE(w, "?");
    EXPECT_TRUE(words.insert(w).second);
    const Scene s = readSceneFromString("name: t\noutput:\n  fields: {quantities: [" + w + "]}\n", "t.yaml");
    ASSERT_EQ(s.output.fields.quantities.size(), 1u);
    EXPECT_EQ(s.output.fields.quantities[0], q);
    EXPECT_NE(resolvedSceneJson(s).find("\"quantities\": [\"" + w + "\"]"), std::string::npos);
  }
}

TEST(EnumNames, WordListJoinsAsTheMessagesDo) {
  EXPECT_EQ(wordList({}), "");
  EXPECT_EQ(wordList({"a"}), "a");
  EXPECT_EQ(wordList({"a", "b"}), "a or b");
  EXPECT_EQ(wordList({"a", "b", "c"}), "a, b or c");
  EXPECT_EQ(wordList(wordsOf<DampingMode>()), "paper_calibrated, paper_literal, tsuji or liggghts");
}

}  // namespace
}  // namespace saw
