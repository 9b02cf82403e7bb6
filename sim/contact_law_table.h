// The table of contact laws (after LAMMPS' granular sub-model registry and HOOMD's pair evaluators): one
// row per law, built from the law's own unit, so that the scene words (app/scene/enum_names.h), the scene
// checks, `sawtooth check`'s law lines, the kernel dispatch (sim/force_kernels.h), the contact-history
// layout (sim/contact_history.h) and the LIGGGHTS export (app/interchange) all read the same rows.
//
// A row: the law's kind (normal, damping, tangential, wall, rolling), its scene word, the ContactParams it
// reads (built from the pair's materials in sim/contact_params.cpp), its history in reals per contact,
// whether it needs the bead spins, the normal law it requires (if any) and its LIGGGHTS word ("" where
// LIGGGHTS has no such law and the export approximates it). Adding a law: its unit in contact_law.h,
// tangential_laws.h, rolling_laws.h or (wall kernels) wall_laws.h, its enumerator in sim/scene.h, and its
// type in one list below (docs/ARCHITECTURE.md, "How to add a contact law").
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "sim/contact_law.h"
#include "sim/rolling_laws.h"
#include "sim/scene.h"
#include "sim/tangential_laws.h"

namespace saw {

enum class LawKind { Normal, Damping, Tangential, Wall, Rolling };

// The wall tangential laws' rows (their kernels: sim/wall_laws.h). The spring laws are the pair units'.
struct KondicWall {
  static constexpr WallTangentialLaw kId = WallTangentialLaw::Kondic;
  static constexpr const char* kWord = "kondic";
  static constexpr int kHistory = 0;
  static constexpr bool kNeedsRotation = true;
  static constexpr int kNormal = kAnyNormal;
  static constexpr const char* kLiggghts = "";  // approximated by `tangential history` (liggghts_deck.cpp)
  static constexpr const char* kParams = "muStatic, muDynamic of the species' wall and plate friction";
};
template <class Tangential>
struct SpringWall {
  using Law = Tangential;
  static constexpr WallTangentialLaw kId = Tangential::kWallId;
  static constexpr const char* kWord = Tangential::kWord;
  static constexpr int kHistory = Tangential::kHistory;
  static constexpr bool kNeedsRotation = true;
  static constexpr int kNormal = Tangential::kNormal;
  static constexpr const char* kLiggghts = Tangential::kLiggghts;
  static constexpr const char* kParams = Tangential::kParams;
};

template <class... Laws>
struct LawList {
  static constexpr std::size_t size = sizeof...(Laws);
};

// The table. Each list's order is its words' order in the scene reader's "one of ..." messages.
using NormalLaws = LawList<HertzLaw, HookeLaw>;
using DampingReadings = LawList<PaperCalibratedDamping, PaperLiteralDamping, TsujiDampingReading, LiggghtsDampingReading>;
using TangentialLaws = LawList<HaffWernerLaw, MindlinLaw, CundallStrackLaw>;
using WallLaws = LawList<KondicWall, SpringWall<MindlinLaw>, SpringWall<CundallStrackLaw>>;
using RollingLaws = LawList<NoRollingLaw, ConstantTorqueRollingLaw, Epsd2RollingLaw>;

struct LawRow {
  LawKind kind;
  int id;                // the enumerator of the kind's scene enum
  const char* word;      // the scene word
  int history;           // reals kept per contact
  bool needsRotation;    // the bead spins are integrated and enter the law
  int normal;            // the NormalLaw it requires, kAnyNormal for none
  const char* liggghts;  // LIGGGHTS' word for it; "" where the export approximates it
  const char* params;    // the ContactParams it reads
};

namespace law_detail {

template <class L>
constexpr LawRow rowOf(LawKind kind) {
  LawRow r{kind, static_cast<int>(L::kId), L::kWord, 0, false, kAnyNormal, L::kLiggghts, L::kParams};
  if constexpr (requires { L::kHistory; }) r.history = L::kHistory;
  if constexpr (requires { L::kNeedsRotation; }) r.needsRotation = L::kNeedsRotation;
  if constexpr (requires { L::kActive; }) r.needsRotation = L::kActive;
  if constexpr (requires { L::kNormal; }) r.normal = L::kNormal;
  return r;
}
template <class... L>
constexpr std::array<LawRow, sizeof...(L)> rowsOf(LawKind kind, LawList<L...>) {
  return {rowOf<L>(kind)...};
}
template <class T, std::size_t A, std::size_t B>
constexpr std::array<T, A + B> join(const std::array<T, A>& a, const std::array<T, B>& b) {
  std::array<T, A + B> out{};
  for (std::size_t i = 0; i < A; ++i) out[i] = a[i];
  for (std::size_t i = 0; i < B; ++i) out[A + i] = b[i];
  return out;
}

}  // namespace law_detail

// Every row, kind by kind.
inline constexpr auto kLawRows = law_detail::join(
    law_detail::join(law_detail::join(law_detail::rowsOf(LawKind::Normal, NormalLaws{}),
                                      law_detail::rowsOf(LawKind::Damping, DampingReadings{})),
                     law_detail::join(law_detail::rowsOf(LawKind::Tangential, TangentialLaws{}),
                                      law_detail::rowsOf(LawKind::Wall, WallLaws{}))),
    law_detail::rowsOf(LawKind::Rolling, RollingLaws{}));

constexpr LawKind kindOf(NormalLaw) { return LawKind::Normal; }
constexpr LawKind kindOf(DampingMode) { return LawKind::Damping; }
constexpr LawKind kindOf(TangentialLaw) { return LawKind::Tangential; }
constexpr LawKind kindOf(WallTangentialLaw) { return LawKind::Wall; }
constexpr LawKind kindOf(RollingLaw) { return LawKind::Rolling; }

// The row of a scene enumerator (every enumerator has one: tests/sim/test_contact_law_table.cpp).
template <class E>
constexpr const LawRow& lawRow(E e) {
  for (const LawRow& r : kLawRows)
    if (r.kind == kindOf(e) && r.id == static_cast<int>(e)) return r;
  return kLawRows[0];
}

// The scene key of a kind ("model.tangential", ...).
const char* lawKey(LawKind kind);

// The reals a scene's laws keep per contact, and where each law's slice starts (tangential first).
struct HistoryLayout {
  int pairReals = 0;        // per bead pair: the pair tangential law's, then the rolling law's
  int wallReals = 0;        // per bead-wall contact: the wall tangential law's, then the rolling law's
  int pairRollingOffset = 0, wallRollingOffset = 0;
};
// friction: the scene integrates rotation and tangential forces (ContactTable::anyFriction); without it
// no law keeps history.
HistoryLayout historyLayout(const Model& m, bool friction);

// A law of the model that needs another normal law than the model's: its key, the words it allows and the
// word found. Empty key: every law fits.
struct LawConflict {
  std::string key, expected, found;
};
LawConflict lawConflict(const Model& m);

// One line per law of the model: "normal hertz (tsuji damping), tangential mindlin [3 reals of history],
// ...", for `sawtooth check` and the run log.
std::string describeLaws(const Model& m);

}  // namespace saw
