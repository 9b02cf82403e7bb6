#include "app/scene/claims_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "app/scene/enum_names.h"
#include "app/scene/scene_input.h"
#include "app/scene/scene_reader_internal.h"

namespace saw {
namespace {

using detail::MapReader;
using detail::SceneBuilder;

const std::vector<std::string> kClaimKeys = {"quote",      "section", "figures", "scenes", "statistic",
                                             "quantities", "rule",    "earlier"};
const std::vector<std::string> kEarlierKeys = {"verdict", "rule"};
const std::vector<std::string> kRuleKeys = {"kind", "lo", "hi", "margin", "unit", "reason"};
const std::vector<std::string> kFigures = {"fig2", "fig3", "fig4", "fig5", "fig6", "fig7", "fig8"};

std::string requiredText(MapReader& m, const std::string& key) {
  std::string s;
  if (!m.text(key, s) || s.empty()) m.fail(key, "a text");
  return s;
}

// A list of plain words; allowed (non-empty): the words it may hold.
std::vector<std::string> wordList(MapReader& m, const std::string& key, bool required,
                                  const std::vector<std::string>& allowed = {}) {
  std::vector<std::string> out;
  if (!m.has(key)) {
    if (required) m.fail(key, "a list");
    return out;
  }
  const YAML::Node n = m.value(key);
  m.markRead(key);
  if (!n.IsSequence() || (required && n.size() == 0)) m.fail(key, required ? "a list of one or more names" : "a list");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string at = m.pathOf(key) + "[" + std::to_string(i) + "]";
    SceneError where(m.locOf(key).file, n[i].Mark().line + 1, n[i].Mark().column + 1, at, "", "");
    if (!n[i].IsScalar() || n[i].Scalar().empty())
      throw SceneError(where.file, where.line, where.column, at, "a name", detail::describeFound(n[i]));
    const std::string w = n[i].Scalar();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), w) == allowed.end())
      throw SceneError(where.file, where.line, where.column, at, "one of " + saw::wordList(allowed), "'" + w + "'",
                       detail::suggestion(w, allowed));
    if (!seen.insert(w).second)
      throw SceneError(where.file, where.line, where.column, at, "each name once", "'" + w + "' again");
    out.push_back(w);
  }
  return out;
}

double ruleNumber(MapReader& r, const std::string& key, detail::Range range) {
  Real v = kNotANumber;
  if (!r.quantity(key, Quantity::Dimensionless, v, range)) r.fail(key, "a number" + (range.text().empty() ? "" : " " + range.text()));
  return v;
}

// Every key of m read: the unread-key check of the scene reader (a key of the list that no row read).
void expectAllRead(const MapReader& m) {
  for (const std::string& k : m.unqueried()) m.fail(k, "no '" + k + "' here (nothing reads it)");
}

// The keys each kind reads, beyond kind, unit and reason; a key of another kind is refused.
ClaimRule readRule(MapReader r, std::size_t quantities) {
  ClaimRule rule;
  if (!r.choice("kind", rule.kind, wordTable<RuleKind>())) r.fail("kind", "one of " + saw::wordList(wordsOf<RuleKind>()));
  std::vector<std::string> keys;
  std::size_t needs = 1;
  switch (rule.kind) {
    case RuleKind::between: keys = {"lo", "hi"}; break;
    case RuleKind::below: keys = {"hi"}; break;
    case RuleKind::within: keys = {"margin"}; break;
    case RuleKind::ratio_within: keys = {"margin"}, needs = 2; break;
    case RuleKind::opposite_signs: needs = 2; break;
  }
  for (const char* k : {"lo", "hi", "margin"})
    if (r.has(k) && std::find(keys.begin(), keys.end(), k) == keys.end())
      r.fail(k, "no '" + std::string(k) + "' for a rule of kind " + nameOf(rule.kind));
  if (rule.kind == RuleKind::between) {
    rule.lo = ruleNumber(r, "lo", detail::Range::any());
    rule.hi = ruleNumber(r, "hi", detail::Range::any());
    if (!(rule.hi > rule.lo)) r.fail("hi", "a number above lo (" + detail::showSi(rule.lo, "") + ")");
  }
  if (rule.kind == RuleKind::below) rule.hi = ruleNumber(r, "hi", detail::Range::any());
  if (rule.kind == RuleKind::within) rule.margin = ruleNumber(r, "margin", detail::Range::positive());
  if (rule.kind == RuleKind::ratio_within) rule.margin = ruleNumber(r, "margin", detail::Range::between(1, INFINITY, true, true));
  r.text("unit", rule.unit);
  rule.reason = requiredText(r, "reason");
  if (needs == 2 && quantities != 2)
    r.fail("kind", "a kind for " + std::to_string(quantities) + (quantities == 1 ? " quantity" : " quantities") + " (" +
                       nameOf(rule.kind) + " compares two quantities)");
  expectAllRead(r);
  return rule;
}

// earlierReport: the file's earlier_report ("" : none, and an `earlier` entry is refused).
PaperClaim readClaim(MapReader& claims, const std::string& id, const std::string& earlierReport) {
  MapReader c = claims.sub(id, kClaimKeys);
  PaperClaim claim;
  claim.id = id;
  claim.line = claims.locOf(id).line;
  claim.quote = requiredText(c, "quote");
  claim.section = requiredText(c, "section");
  claim.figures = wordList(c, "figures", false, kFigures);
  claim.scenes = wordList(c, "scenes", false);
  claim.statistic = requiredText(c, "statistic");
  claim.quantities = wordList(c, "quantities", true);
  if (!c.has("rule")) c.fail("rule", "a map with keys kind, unit, reason and the kind's bounds");
  claim.rule = readRule(c.sub("rule", kRuleKeys), claim.quantities.size());
  if (c.has("earlier") && earlierReport.empty())
    c.fail("earlier", "no 'earlier' without the top-level earlier_report that names the report it comes from");
  if (c.has("earlier")) {
    MapReader e = c.sub("earlier", kEarlierKeys);
    EarlierVerdict earlier;
    if (!e.choice("verdict", earlier.verdict, wordTable<Verdict>()))
      e.fail("verdict", "one of " + saw::wordList(wordsOf<Verdict>()));
    earlier.rule = requiredText(e, "rule");
    expectAllRead(e);
    claim.earlier = earlier;
  }
  expectAllRead(c);
  return claim;
}

bool plainId(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_';
  });
}

}  // namespace

ClaimsFile readClaimsFromString(const std::string& text, const std::string& displayName) {
  const YAML::Node doc = loadYamlDocument(text, displayName);
  SceneBuilder b(displayName);
  MapReader root(b, doc, "", {"claims", "earlier_report"});
  if (!root.has("claims")) root.fail("claims", "a map of claims by id");
  MapReader claims = root.sub("claims", {});
  ClaimsFile file;
  file.path = displayName;
  root.text("earlier_report", file.earlierReport);
  if (claims.node().size() == 0) root.fail("claims", "one claim or more");
  for (auto it = claims.node().begin(); it != claims.node().end(); ++it) {
    const std::string id = it->first.Scalar();
    if (!plainId(id)) claims.fail(id, "a claim id of lower-case letters, digits and '_'");
    file.claims.push_back(readClaim(claims, id, file.earlierReport));
  }
  expectAllRead(root);
  return file;
}

ClaimsFile readClaimsFile(const std::string& path) {
  std::string text;
  const std::string why = readSceneFile(path, text);
  if (!why.empty()) throw SceneError(path, 0, 0, "", "a claims file", why);
  return readClaimsFromString(text, path);
}

std::string defaultClaimsPath() {
  if (std::filesystem::exists("scenes/claims.yaml")) return "scenes/claims.yaml";
  return std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/claims.yaml";
}

}  // namespace saw
