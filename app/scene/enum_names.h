// The word of every scene enum, one table per enum: the YAML reader parses with it, and the resolved
// scene, run.json, the trade-off files and `bench` print with it, so a word is spelled in one place.
// RunStatus (app/run/run_status.h), the status of run.json and of a checkpoint, is here too.
// Each table lists its words in the order the reader's "one of ..." message gives them.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/report/claims.h"
#include "app/report/verdict.h"
#include "sim/contact_law_table.h"
#include "app/run/run_status.h"
#include "sim/scene.h"

namespace saw {

template <class E>
struct EnumWord {
  E value;
  const char* word;  // a literal: nameOf() hands it to printf and std::string alike
};

// Specialised below for each enum: `table`, one entry per enumerator.
template <class E>
struct EnumNames;

template <>
struct EnumNames<ToothOrientation> {
  static constexpr std::array<EnumWord<ToothOrientation>, 2> table{
      {{ToothOrientation::SteepLeft, "steep_left"}, {ToothOrientation::SteepRight, "steep_right"}}};
};

template <>
struct EnumNames<RestitutionMixing> {
  static constexpr std::array<EnumWord<RestitutionMixing>, 3> table{{{RestitutionMixing::Geometric, "geometric"},
                                                                     {RestitutionMixing::Arithmetic, "arithmetic"},
                                                                     {RestitutionMixing::Min, "min"}}};
};

template <>
struct EnumNames<DriveDirection> {
  static constexpr std::array<EnumWord<DriveDirection>, 2> table{
      {{DriveDirection::Horizontal, "horizontal"}, {DriveDirection::Vertical, "vertical"}}};
};

template <>
struct EnumNames<Dimension> {
  static constexpr std::array<EnumWord<Dimension>, 2> table{{{Dimension::Slab, "slab"}, {Dimension::Planar, "planar"}}};
};

// The contact laws' words are their rows in the law table (sim/contact_law_table.h).
template <class E, class... Laws>
constexpr std::array<EnumWord<E>, sizeof...(Laws)> lawWords(LawList<Laws...>) {
  return {{{Laws::kId, Laws::kWord}...}};
}

template <>
struct EnumNames<NormalLaw> {
  static constexpr auto table = lawWords<NormalLaw>(NormalLaws{});
};

template <>
struct EnumNames<DampingMode> {
  static constexpr auto table = lawWords<DampingMode>(DampingReadings{});
};

template <>
struct EnumNames<TangentialLaw> {
  static constexpr auto table = lawWords<TangentialLaw>(TangentialLaws{});
};

template <>
struct EnumNames<WallTangentialLaw> {
  static constexpr auto table = lawWords<WallTangentialLaw>(WallLaws{});
};

template <>
struct EnumNames<RollingLaw> {
  static constexpr auto table = lawWords<RollingLaw>(RollingLaws{});
};

template <>
struct EnumNames<WallContactOrder> {
  static constexpr std::array<EnumWord<WallContactOrder>, 2> table{
      {{WallContactOrder::AsFound, "as_found"}, {WallContactOrder::Reversed, "reversed"}}};
};
template <>
struct EnumNames<KnReading> {
  static constexpr std::array<EnumWord<KnReading>, 2> table{
      {{KnReading::Hertz, "hertz"}, {KnReading::LiteralOcr, "literal_ocr"}}};
};

template <>
struct EnumNames<Integrator> {
  static constexpr std::array<EnumWord<Integrator>, 2> table{
      {{Integrator::Gear5, "gear5"}, {Integrator::Verlet, "verlet"}}};
};

template <>
struct EnumNames<Output::Corner> {
  static constexpr std::array<EnumWord<Output::Corner>, 4> table{{{Output::Corner::TopLeft, "top_left"},
                                                                  {Output::Corner::TopRight, "top_right"},
                                                                  {Output::Corner::BottomLeft, "bottom_left"},
                                                                  {Output::Corner::BottomRight, "bottom_right"}}};
};

template <>
struct EnumNames<Output::View> {
  static constexpr std::array<EnumWord<Output::View>, 2> table{{{Output::View::Side, "side"},
                                                                {Output::View::Perspective, "perspective"}}};
};

template <>
struct EnumNames<FieldQuantity> {
  static constexpr std::array<EnumWord<FieldQuantity>, 5> table{
      {{FieldQuantity::PackingFraction, "packing_fraction"},
       {FieldQuantity::Concentration, "concentration"},
       {FieldQuantity::Velocity, "velocity"},
       {FieldQuantity::GranularTemperature, "granular_temperature"},
       {FieldQuantity::Stress, "stress"}}};
};

template <>
struct EnumNames<TrajectoryFormat> {
  static constexpr std::array<EnumWord<TrajectoryFormat>, 2> table{
      {{TrajectoryFormat::Vtk, "vtk"}, {TrajectoryFormat::LammpsDump, "lammps_dump"}}};
};

template <>
struct EnumNames<InitialFormat> {
  static constexpr std::array<EnumWord<InitialFormat>, 3> table{{{InitialFormat::Auto, "auto"},
                                                                 {InitialFormat::ParticleCsv, "csv"},
                                                                 {InitialFormat::LammpsData, "lammps_data"}}};
};

// A claim's verdict, as the reports, their JSON twins and the sensitivity records write it.
template <>
struct EnumNames<Verdict> {
  static constexpr std::array<EnumWord<Verdict>, 4> table{{{Verdict::agrees, "agrees"},
                                                         {Verdict::disagrees, "disagrees"},
                                                         {Verdict::inconclusive, "inconclusive"},
                                                         {Verdict::not_measured, "not_measured"}}};
};

// Whether a study's point has a claim's runs: a report writes "missing" or "not run" in place of a verdict.
template <>
struct EnumNames<ClaimRuns> {
  static constexpr std::array<EnumWord<ClaimRuns>, 3> table{
      {{ClaimRuns::complete, "complete"}, {ClaimRuns::missing, "missing"}, {ClaimRuns::not_run, "not run"}}};
};

// The rule kinds of scenes/claims.yaml.
template <>
struct EnumNames<RuleKind> {
  static constexpr std::array<EnumWord<RuleKind>, 5> table{{{RuleKind::between, "between"},
                                                          {RuleKind::below, "below"},
                                                          {RuleKind::within, "within"},
                                                          {RuleKind::ratio_within, "ratio_within"},
                                                          {RuleKind::opposite_signs, "opposite_signs"}}};
};

// How a run ended (run.json) or stands (a checkpoint).
template <>
struct EnumNames<RunStatus> {
  static constexpr std::array<EnumWord<RunStatus>, 5> table{{{RunStatus::Running, "running"},
                                                             {RunStatus::Completed, "completed"},
                                                             {RunStatus::Interrupted, "interrupted"},
                                                             {RunStatus::Aborted, "aborted"},
                                                             {RunStatus::WriteFailed, "write_failed"}}};
};

// The word of e. Every enumerator has one (tests/app/test_enum_names.cpp checks each table is complete).
template <class E>
constexpr const char* nameOf(E e) {
  for (const EnumWord<E>& w : EnumNames<E>::table)
    if (w.value == e) return w.word;
  return "?";
}

// The enumerator whose word is exactly `word`, or nothing.
template <class E>
constexpr std::optional<E> parse(std::string_view word) {
  for (const EnumWord<E>& w : EnumNames<E>::table)
    if (word == w.word) return w.value;
  return std::nullopt;
}

// The valid words, in table order (for "one of ..." and "did you mean").
template <class E>
std::vector<std::string> wordsOf() {
  std::vector<std::string> words;
  for (const EnumWord<E>& w : EnumNames<E>::table) words.emplace_back(w.word);
  return words;
}

// The table as (word, value) pairs, the form MapReader::choice takes.
template <class E>
std::vector<std::pair<std::string, E>> wordTable() {
  std::vector<std::pair<std::string, E>> pairs;
  for (const EnumWord<E>& w : EnumNames<E>::table) pairs.emplace_back(w.word, w.value);
  return pairs;
}

// "a, b or c": the words joined as the reader's and the command line's messages list them.
std::string wordList(const std::vector<std::string>& words);

}  // namespace saw
