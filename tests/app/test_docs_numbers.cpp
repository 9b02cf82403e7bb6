// The hand-written documents quote a study's results only as its generated report states them.
//
// A paragraph (with the table it introduces) of README.md or of a hand-written page in docs/ that names a generated report —
// REPRODUCTION.md (`sawtooth figures`), VALIDATION.md (`validate liggghts`), SENSITIVITY.md
// (`sensitivity`), TRADEOFF.md (`tradeoff`) — may quote a result: a number followed by "%", "points" or
// "beads/s", or either side of a "±". Each such number must appear in one of the reports that paragraph
// names, so a report regenerated with other numbers makes this test fail until the prose follows it.
// Settings (dt, caps, frequencies) are not results and are not checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace saw {
namespace {

namespace fs = std::filesystem;

// The generated reports, by the name prose cites them with, and where each is written.
const std::map<std::string, std::string>& generatedReports() {
  static const std::map<std::string, std::string> reports = {{"REPRODUCTION.md", "REPRODUCTION.md"},
                                                             {"VALIDATION.md", "docs/VALIDATION.md"},
                                                             {"SENSITIVITY.md", "docs/SENSITIVITY.md"},
                                                             {"TRADEOFF.md", "docs/TRADEOFF.md"}};
  return reports;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Blocks between blank lines; a table belongs to the paragraph before it, which introduces it.
std::vector<std::string> paragraphs(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line, block;
  const auto flush = [&] {
    if (block.empty()) return;
    const bool table = block.find_first_not_of(" \t") != std::string::npos && block[block.find_first_not_of(" \t")] == '|';
    if (table && !out.empty()) out.back() += block;
    else out.push_back(block);
    block.clear();
  };
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t") == std::string::npos) flush();
    else block += line + "\n";
  }
  flush();
  return out;
}

// The result numbers of a paragraph, each once: before "%", "points", "beads/s", or around "±".
std::vector<std::string> resultNumbers(const std::string& paragraph) {
  static const std::regex unit(R"(([0-9]+(?:\.[0-9]+)?)\s?(?:%|points\b|percentage points\b|beads/s\b))");
  static const std::regex plusMinus(R"(([0-9]+(?:\.[0-9]+)?)\s?±\s?([0-9]+(?:\.[0-9]+)?))");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(paragraph.begin(), paragraph.end(), unit); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  for (auto it = std::sregex_iterator(paragraph.begin(), paragraph.end(), plusMinus); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]), out.push_back((*it)[2]);
  // Each number once, in the order of its first appearance.
  std::vector<std::string> unique;
  for (const std::string& n : out)
    if (std::find(unique.begin(), unique.end(), n) == unique.end()) unique.push_back(n);
  return unique;
}

// Whether `number` stands in `text` as a number of its own (not inside a longer one: "2.3" is not in "12.35").
bool holdsNumber(const std::string& text, const std::string& number) {
  const auto isNumberChar = [](char c) { return (c >= '0' && c <= '9') || c == '.'; };
  for (std::size_t at = text.find(number); at != std::string::npos; at = text.find(number, at + 1)) {
    const bool before = at > 0 && isNumberChar(text[at - 1]);
    const std::size_t end = at + number.size();
    // A trailing full stop ends a sentence, not the number.
    const bool after = end < text.size() && (isNumberChar(text[end]) &&
                                             !(text[end] == '.' && (end + 1 >= text.size() || !isNumberChar(text[end + 1]))));
    if (!before && !after) return true;
  }
  return false;
}

struct Unquoted {
  std::string file, number, paragraphStart;
};

// Every result number of `doc` that no report its paragraph names holds.
std::vector<Unquoted> unquotedNumbers(const std::string& docName, const std::string& doc,
                                      const std::map<std::string, std::string>& reportTexts) {
  std::vector<Unquoted> out;
  for (const std::string& p : paragraphs(doc)) {
    std::vector<const std::string*> named;
    for (const auto& [name, text] : reportTexts)
      if (p.find(name) != std::string::npos) named.push_back(&text);
    if (named.empty()) continue;
    for (const std::string& n : resultNumbers(p)) {
      bool held = false;
      for (const std::string* t : named) held = held || holdsNumber(*t, n);
      if (!held) out.push_back({docName, n, p.substr(0, 100)});
    }
  }
  return out;
}

TEST(DocsNumbers, CheckerFindsANumberTheReportDoesNotHold) {
  const std::map<std::string, std::string> reports = {{"REPRODUCTION.md", "horizontal 53.2 ± 1.1 %, vertical 12.3 %"}};
  EXPECT_TRUE(unquotedNumbers("a", "REPRODUCTION.md: 53.2 % against 12.3 %.\n", reports).empty());
  const auto stale = unquotedNumbers("a", "REPRODUCTION.md gives 17.6 % and 53.2 ± 1.4 points.\n", reports);
  ASSERT_EQ(stale.size(), 2u);
  EXPECT_EQ(stale[0].number, "17.6");
  EXPECT_EQ(stale[1].number, "1.4");
  // A paragraph that names no report is not checked; a number inside a longer one does not count.
  EXPECT_TRUE(unquotedNumbers("a", "Elsewhere 17.6 %.\n", reports).empty());
  // A table is checked with the paragraph that introduces it.
  const auto table = unquotedNumbers("a", "As REPRODUCTION.md has it:\n\n| q |\n|---|\n| 17.6 % |\n", reports);
  ASSERT_EQ(table.size(), 1u);
  EXPECT_EQ(table[0].number, "17.6");
  EXPECT_FALSE(holdsNumber("12.35", "2.3"));
  EXPECT_TRUE(holdsNumber("is 12.3.", "12.3"));
}

TEST(DocsNumbers, HandWrittenDocsQuoteOnlyWhatTheReportsHold) {
  const fs::path root = SAWTOOTH_SOURCE_DIR;
  std::map<std::string, std::string> reportTexts;
  for (const auto& [name, path] : generatedReports()) {
    ASSERT_TRUE(fs::exists(root / path)) << path;
    reportTexts[name] = readText(root / path);
  }
  std::vector<fs::path> docs = {root / "README.md"};
  for (const auto& e : fs::directory_iterator(root / "docs"))
    if (e.path().extension() == ".md") docs.push_back(e.path());
  std::vector<Unquoted> all;
  for (const fs::path& d : docs) {
    const std::string rel = fs::relative(d, root).string();
    bool generated = false;
    for (const auto& [name, path] : generatedReports()) generated = generated || rel == path;
    if (generated) continue;
    for (Unquoted& u : unquotedNumbers(rel, readText(d), reportTexts)) all.push_back(u);
  }
  for (const Unquoted& u : all)
    ADD_FAILURE() << u.file << ": " << u.number << " is in no report its paragraph names: \"" << u.paragraphStart
                  << "...\"";
}

}  // namespace
}  // namespace saw
