#include "app/scene/claims_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "app/scene/enum_names.h"
#include "app/scene/scene_input.h"
#include "app/scene/scene_key_rows.h"
#include "app/scene/scene_keys_reference.h"
#include "app/scene/scene_reader_internal.h"

namespace saw {
namespace {

using detail::MapReader;
using detail::SceneBuilder;

const std::vector<std::string> kFigures = {"fig2", "fig3", "fig4", "fig5", "fig6", "fig7", "fig8"};

// One claim being read; the file's earlier_report decides whether an `earlier` entry may stand.
struct ClaimReading {
  PaperClaim claim;
  const ClaimsFile* file = nullptr;
};

// Rows are read, never written: a claims file is not part of a resolved scene.
template <class O, class R>
SceneKey claimRow(const char* name, const char* type, const char* meaning, R read) {
  SceneKey k = detail::customKey<O>(name, "", type, meaning, read, [](std::string&, int, const O&, const Scene&) {});
  k.inResolvedScene = false;
  return k;
}

// A row whose map the parent row reads itself: its keys are listed for the reference and the
// did-you-mean, and read with the checks that involve several of them.
SceneKey withKeys(SceneKey k, std::vector<SceneKey> keys) {
  k.keys = std::move(keys);
  for (SceneKey& c : k.keys) c.inResolvedScene = false;
  return k;
}

template <class O>
SceneKey documented(const char* name, const char* type, const char* meaning) {
  return claimRow<O>(name, type, meaning, [](MapReader&, O&, SceneBuilder&) {});
}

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
  return rule;
}

SceneKey ruleRow() {
  SceneKey k = claimRow<ClaimReading>(
      "rule", "map", "how the statistic decides: the kind, its bounds and the reason for them; required",
      [](MapReader&, ClaimReading&, SceneBuilder&) {});
  k = withKeys(std::move(k),
               {documented<ClaimReading>("kind", "one of", "how the interval is compared with the region (docs/CLAIMS.md); required"),
                documented<ClaimReading>("lo", "number", "between: the lower bound of the region"),
                documented<ClaimReading>("hi", "number", "between, below: the upper bound (above lo)"),
                documented<ClaimReading>("margin", "number", "within: ±margin (> 0); ratio_within: the factor (> 1)"),
                documented<ClaimReading>("unit", "text", "the unit of lo, hi and margin"),
                documented<ClaimReading>("reason", "text", "why this margin: the claim's words read as a number; required")});
  k.keys[0].words = wordsOf<RuleKind>();
  k.read = [](const SceneKey& self, MapReader& m, void* o, SceneBuilder&) {
    ClaimReading& c = detail::ownerAs<ClaimReading>(o);
    if (!m.has("rule")) m.fail("rule", "a map with keys kind, unit, reason and the kind's bounds");
    c.claim.rule = readRule(m.sub("rule", detail::keyNames(self)), c.claim.quantities.size());
  };
  return k;
}

SceneKey earlierRow() {
  SceneKey k = withKeys(
      claimRow<ClaimReading>("earlier", "map",
                             "the verdict under the rule of the report earlier_report names, and that rule in words",
                             [](MapReader&, ClaimReading&, SceneBuilder&) {}),
      {documented<ClaimReading>("verdict", "one of", "the verdict under the earlier rule; required"),
       documented<ClaimReading>("rule", "text", "the earlier rule in words; required")});
  k.keys[0].words = wordsOf<Verdict>();
  k.read = [](const SceneKey& self, MapReader& m, void* o, SceneBuilder&) {
    ClaimReading& c = detail::ownerAs<ClaimReading>(o);
    if (!m.has("earlier")) return;
    if (c.file->earlierReport.empty())
      m.fail("earlier", "no 'earlier' without the top-level earlier_report that names the report it comes from");
    MapReader e = m.sub("earlier", detail::keyNames(self));
    EarlierVerdict earlier;
    if (!e.choice("verdict", earlier.verdict, wordTable<Verdict>()))
      e.fail("verdict", "one of " + saw::wordList(wordsOf<Verdict>()));
    earlier.rule = requiredText(e, "rule");
    c.claim.earlier = earlier;
  };
  return k;
}

std::vector<SceneKey> claimRows() {
  return {
      claimRow<ClaimReading>("quote", "text", "the paper's words; required",
                             [](MapReader& m, ClaimReading& c, SceneBuilder&) { c.claim.quote = requiredText(m, "quote"); }),
      claimRow<ClaimReading>("section", "text", "the paper's section (\"3.1\"); required",
                             [](MapReader& m, ClaimReading& c, SceneBuilder&) { c.claim.section = requiredText(m, "section"); }),
      claimRow<ClaimReading>("figures", "list of figures", "the figure runs the claim reads (fig2 ... fig8)",
                             [](MapReader& m, ClaimReading& c, SceneBuilder&) {
                               c.claim.figures = wordList(m, "figures", false, kFigures);
                             }),
      claimRow<ClaimReading>("scenes", "list of names", "the scene stems or study points that measure it",
                             [](MapReader& m, ClaimReading& c, SceneBuilder&) { c.claim.scenes = wordList(m, "scenes", false); }),
      claimRow<ClaimReading>("statistic", "text", "what is measured per seed and how it is reduced; required",
                             [](MapReader& m, ClaimReading& c, SceneBuilder&) {
                               c.claim.statistic = requiredText(m, "statistic");
                             }),
      claimRow<ClaimReading>("quantities", "list of names", "the quantities the rule reads, in order; required",
                             [](MapReader& m, ClaimReading& c, SceneBuilder&) {
                               c.claim.quantities = wordList(m, "quantities", true);
                             }),
      ruleRow(),
      earlierRow(),
  };
}

bool plainId(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_';
  });
}

void readClaims(const SceneKey& self, MapReader& m, ClaimsFile& file, SceneBuilder& b) {
  if (!m.has("claims")) m.fail("claims", "a map of claims by id");
  MapReader claims = m.sub("claims", {});
  if (claims.node().size() == 0) m.fail("claims", "one claim or more");
  for (auto it = claims.node().begin(); it != claims.node().end(); ++it) {
    const std::string id = it->first.Scalar();
    if (!plainId(id)) claims.fail(id, "a claim id of lower-case letters, digits and '_'");
    ClaimReading c;
    c.claim.id = id;
    c.claim.line = claims.locOf(id).line;
    c.file = &file;
    MapReader cm = claims.sub(id, detail::keyNames(self));
    detail::readKeys(self, cm, &c, b);
    file.claims.push_back(std::move(c.claim));
  }
}

SceneKey buildClaimsTable() {
  SceneKey root = detail::keyRow<ClaimsFile>("", "", "map", "a claims file");
  root.childOwner = typeid(ClaimsFile);
  root.inResolvedScene = false;
  SceneKey claims = claimRow<ClaimsFile>("claims", "map by id",
                                         "the claims, by id (lower-case letters, digits, '_'), in the paper's order; "
                                         "required",
                                         [](MapReader&, ClaimsFile&, SceneBuilder&) {});
  claims.keys = claimRows();
  claims.childOwner = typeid(ClaimReading);
  claims.read = [](const SceneKey& self, MapReader& m, void* o, SceneBuilder& b) {
    readClaims(self, m, detail::ownerAs<ClaimsFile>(o), b);
  };
  root.keys = {
      claimRow<ClaimsFile>("earlier_report", "text",
                           "the report whose verdicts the claims' earlier entries hold (needed by any earlier:)",
                           [](MapReader& m, ClaimsFile& f, SceneBuilder&) { m.text("earlier_report", f.earlierReport); }),
      std::move(claims),
  };
  return root;
}

constexpr const char* kClaimsIntro =
    "Every key of the claims file (scenes/claims.yaml; the rules are explained in docs/CLAIMS.md),\n"
    "generated from the reader's own key table by `sawtooth keys --claims --markdown` (a test fails when\n"
    "this file differs from it). `<id>` is a claim's id. A key the table does not hold (with \"did you\n"
    "mean\"), a wrong value, a rule key its kind does not read, is exit 2 naming the file, line, column and\n"
    "key path, before anything runs.";

}  // namespace

const SceneKey& claimsFileKeys() {
  static const SceneKey table = buildClaimsTable();
  return table;
}

std::string claimsFileKeysMarkdown() { return inputKeysMarkdown(claimsFileKeys(), "Claims file keys", kClaimsIntro); }

ClaimsFile readClaimsFromString(const std::string& text, const std::string& displayName) {
  const YAML::Node doc = loadYamlDocument(text, displayName);
  SceneBuilder b(displayName);
  ClaimsFile file;
  file.path = displayName;
  MapReader root(b, doc, "", detail::keyNames(claimsFileKeys()));
  detail::readKeys(claimsFileKeys(), root, &file, b);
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
