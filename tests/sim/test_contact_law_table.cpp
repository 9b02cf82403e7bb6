// The law table (sim/contact_law_table.h): every enumerator of the law enums has exactly one row, the words
// of a kind are distinct, each row says what its unit declares, the history layout gives each law its
// slice, and a law that needs the other normal law is named.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "sim/contact_law_table.h"

namespace saw {
namespace {

// every: all enumerators, listed by hand, so that one without a row fails here.
template <class E>
void expectRows(const std::vector<E>& every) {
  std::set<std::string> words;
  int rows = 0;
  for (const LawRow& r : kLawRows) rows += r.kind == kindOf(every[0]);
  EXPECT_EQ(rows, static_cast<int>(every.size()));
  for (E e : every) {
    const LawRow& r = lawRow(e);
    EXPECT_EQ(r.kind, kindOf(e));
    EXPECT_EQ(r.id, static_cast<int>(e));
    EXPECT_TRUE(words.insert(r.word).second) << r.word;
  }
}

TEST(ContactLawTable, EveryEnumeratorHasOneRow) {
  expectRows<NormalLaw>({NormalLaw::Hertz, NormalLaw::Hooke});
  expectRows<DampingMode>({DampingMode::PaperCalibrated, DampingMode::PaperLiteral, DampingMode::Tsuji, DampingMode::Liggghts});
  expectRows<TangentialLaw>({TangentialLaw::HaffWerner, TangentialLaw::Mindlin, TangentialLaw::CundallStrack});
  expectRows<WallTangentialLaw>({WallTangentialLaw::Kondic, WallTangentialLaw::Mindlin, WallTangentialLaw::CundallStrack});
  expectRows<RollingLaw>({RollingLaw::None, RollingLaw::ConstantTorque, RollingLaw::Epsd2});
}

// The rows carry what the units declare: the springs keep 3 reals, the memoryless laws none.
TEST(ContactLawTable, RowsCarryTheUnitsDeclarations) {
  EXPECT_EQ(lawRow(TangentialLaw::Mindlin).history, 3);
  EXPECT_EQ(lawRow(TangentialLaw::CundallStrack).history, 3);
  EXPECT_EQ(lawRow(TangentialLaw::HaffWerner).history, 0);
  EXPECT_EQ(lawRow(WallTangentialLaw::Kondic).history, 0);
  EXPECT_EQ(lawRow(WallTangentialLaw::Mindlin).history, 3);
  EXPECT_EQ(lawRow(RollingLaw::Epsd2).history, 3);
  EXPECT_EQ(lawRow(RollingLaw::ConstantTorque).history, 0);
  EXPECT_TRUE(lawRow(RollingLaw::Epsd2).needsRotation);
  EXPECT_FALSE(lawRow(RollingLaw::None).needsRotation);
  EXPECT_EQ(lawRow(TangentialLaw::Mindlin).normal, static_cast<int>(NormalLaw::Hertz));
  EXPECT_EQ(lawRow(TangentialLaw::CundallStrack).normal, static_cast<int>(NormalLaw::Hooke));
  EXPECT_EQ(std::string(lawRow(NormalLaw::Hooke).liggghts), "model hooke");
  EXPECT_EQ(std::string(lawRow(RollingLaw::Epsd2).liggghts), "rolling_friction epsd2");
  EXPECT_EQ(std::string(lawRow(TangentialLaw::HaffWerner).liggghts), "") << "LIGGGHTS has no such law";
}

TEST(ContactLawTable, HistoryLayoutGivesEachLawItsSlice) {
  Model m;
  EXPECT_EQ(historyLayout(m, true).pairReals, 0) << "the paper's laws keep nothing";
  m.tangential = TangentialLaw::Mindlin;
  m.rolling = RollingLaw::Epsd2;
  const HistoryLayout l = historyLayout(m, true);
  EXPECT_EQ(l.pairReals, 6);
  EXPECT_EQ(l.pairRollingOffset, 3);
  EXPECT_EQ(l.wallReals, 3) << "Kondic at the walls: the rolling spring alone";
  EXPECT_EQ(l.wallRollingOffset, 0);
  EXPECT_EQ(historyLayout(m, false).pairReals, 0) << "no friction: no tangential or rolling law runs";
}

TEST(ContactLawTable, ALawOfTheOtherNormalLawIsNamed) {
  Model m;
  EXPECT_TRUE(lawConflict(m).key.empty());
  m.tangential = TangentialLaw::CundallStrack;
  const LawConflict c = lawConflict(m);
  EXPECT_EQ(c.key, "model.tangential");
  EXPECT_EQ(c.found, "cundall_strack");
  EXPECT_EQ(c.expected, "haff_werner or mindlin (model.normal: hertz; cundall_strack needs hooke)");
  m.normal = NormalLaw::Hooke;
  EXPECT_TRUE(lawConflict(m).key.empty());
  m.wallTangential = WallTangentialLaw::Mindlin;
  EXPECT_EQ(lawConflict(m).key, "model.wall_tangential");
}

}  // namespace
}  // namespace saw
