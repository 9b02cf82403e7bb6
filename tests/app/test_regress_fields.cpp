// `sawtooth regress` compares coarse-grained field files like snapshots: a suite case names field files
// and columns with tolerances (tolerances.fields), record keeps those files, check reports each column's
// largest deviation over the grid's nodes and the node where it occurs. An unchanged run passes; a
// deliberately changed field value fails naming the file, the column, the deviation and the node; a
// changed restitution fails in the fields too; bad field keys are exit 2 naming the key, and a case whose
// run writes no fields is refused at record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "regress_test_support.h"

namespace saw {
namespace {

using namespace regress_test;

// The tiny suite with fields every 0.05 s in both cases (frames 0, 1, 2 of the 0.1 s run), compared in
// the mean and in frame 1; extraB is added to case b's set list.
std::string fieldSuite(const std::string& fieldTolerances, const std::string& extraB = "") {
  return "name: tiny_fields\n"
         "snapshots: [end]\n"
         "set: [\"output.fields.every=0.05 s\"]\n"
         "tolerances:\n"
         "  series: {q: 5}\n"
         "  fields: " + fieldTolerances + "\n"
         "cases:\n"
         "  - {name: a, scene: tiny.yaml}\n"
         "  - {name: b, scene: tiny.yaml, set: [\"drive.direction=vertical\"" + extraB + "]}\n";
}

const char* kTolerances = "{fields_mean.csv: {packing_fraction: 1e-9, stress_yy: 1e-6}, fields_000001.csv: {vx: 1e-9}}";

fs::path recordedFields(const std::string& name) {
  const fs::path d = tempDir(name);
  writeText(d / "tiny.yaml", tinyScene());
  writeText(d / "suite.yaml", fieldSuite(kTolerances));
  const Outcome rec = sawtooth("regress record suite.yaml --baseline baseline --quiet", d);
  EXPECT_EQ(rec.code, 0) << rec.out << rec.err;
  return d;
}

TEST(RegressFields, UnchangedFieldsPass) {
  const fs::path d = recordedFields("fields_unchanged");
  for (const char* f : {"a/fields/fields_mean.csv", "a/fields/fields_000001.csv", "b/fields/fields_mean.csv"})
    EXPECT_TRUE(fs::exists(d / "baseline" / f)) << f;
  EXPECT_FALSE(fs::exists(d / "baseline/a/fields/fields_000002.csv")) << "only the compared files are kept";
  const Outcome o = sawtooth("regress check suite.yaml --baseline baseline --out report", d);
  EXPECT_EQ(o.code, 0) << o.out << o.err;
  EXPECT_TRUE(contains(caseLine(o.out, "a"), "3 field columns within tolerance")) << o.out;
  EXPECT_TRUE(contains(caseLine(o.out, "b"), "ok   b:")) << o.out;
  EXPECT_TRUE(contains(readText(d / "report/report.html"), "<td>fields_mean.csv</td><td>stress_yy</td>"));
  removeUnlessFailed(d);
}

// One value of the baseline's mean packing fraction moved by 0.25 (at the densest node): the check fails
// case a naming the file, the column, the deviation 0.25 and that node's x, y; case b passes.
TEST(RegressFields, AChangedFieldValueFailsNamingTheNode) {
  const fs::path d = recordedFields("fields_changed");
  const fs::path mean = d / "baseline/a/fields/fields_mean.csv";
  std::istringstream in(readText(mean));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GT(lines.size(), 3u);
  auto cells = [](const std::string& line) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    return c;
  };
  const std::vector<std::string> header = cells(lines[1]);
  const std::size_t col = static_cast<std::size_t>(std::find(header.begin(), header.end(), "packing_fraction") - header.begin());
  ASSERT_LT(col, header.size());
  std::size_t densest = 2;
  for (std::size_t r = 2; r < lines.size(); ++r)
    if (std::stod(cells(lines[r])[col]) > std::stod(cells(lines[densest])[col])) densest = r;
  std::vector<std::string> row = cells(lines[densest]);
  char value[40], where[120];
  std::snprintf(value, sizeof value, "%.9g", std::stod(row[col]) + 0.25);
  std::snprintf(where, sizeof where, "at x = %.4f m, y = %.4f m", std::stod(row[0]), std::stod(row[1]));
  row[col] = value;
  std::string changed;
  for (std::size_t k = 0; k < row.size(); ++k) changed += (k ? "," : "") + row[k];
  lines[densest] = changed;
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  writeText(mean, text);

  const Outcome o = sawtooth("regress check suite.yaml --baseline baseline --out report", d);
  EXPECT_EQ(o.code, 1) << o.out << o.err;
  const std::string a = caseLine(o.out, "a");
  EXPECT_TRUE(contains(a, std::string("FAIL a: fields_mean.csv packing_fraction off by 0.25 ") + where + " (tolerance 1e-09)"))
      << a << "\nexpected " << where;
  EXPECT_FALSE(contains(a, "stress_yy off by")) << a;
  EXPECT_TRUE(contains(caseLine(o.out, "b"), "ok   b:")) << o.out;
  removeUnlessFailed(d);
}

// A changed restitution changes the bed's motion: case b's fields (and state) differ, case a passes.
TEST(RegressFields, AChangedRestitutionFailsInTheFields) {
  const fs::path d = recordedFields("fields_restitution");
  writeText(d / "suite.yaml", fieldSuite(kTolerances, ", \"species[0].restitution=0.5\""));
  const Outcome o = sawtooth("regress check suite.yaml --baseline baseline --out report", d);
  EXPECT_EQ(o.code, 1) << o.out << o.err;
  EXPECT_TRUE(contains(caseLine(o.out, "b"), "fields_000001.csv vx off by ")) << o.out;
  EXPECT_TRUE(contains(caseLine(o.out, "a"), "ok   a:")) << o.out;
  removeUnlessFailed(d);
}

TEST(RegressFields, BadFieldKeysAreExit2AndAMissingFieldFileIsRefused) {
  const fs::path d = tempDir("fields_bad");
  writeText(d / "tiny.yaml", tinyScene());
  auto check = [&](const std::string& tolerances, const std::string& says) {
    writeText(d / "suite.yaml", fieldSuite(tolerances));
    const Outcome o = sawtooth("regress record suite.yaml --baseline baseline --quiet", d);
    EXPECT_EQ(o.code, 2) << tolerances << "\n" << o.out << o.err;
    EXPECT_TRUE(contains(o.err, "suite.yaml:6")) << o.err;
    EXPECT_TRUE(contains(o.err, says)) << o.err;
  };
  check("{fields_mean.csv: {packing_fractoin: 0.1}}", "did you mean 'packing_fraction'?");
  check("{field_mean.csv: {vx: 0.1}}", "did you mean 'fields_mean.csv'?");
  check("{fields_mean.csv: {vx: -1}}", "tolerances.fields.fields_mean.csv.vx");
  // A frame the 0.1 s run never writes (frame 9 of 0.05 s frames): nothing is recorded.
  writeText(d / "suite.yaml", fieldSuite("{fields_000009.csv: {vx: 0.1}}"));
  const Outcome o = sawtooth("regress record suite.yaml --baseline baseline --quiet", d);
  EXPECT_EQ(o.code, 2) << o.out << o.err;
  EXPECT_TRUE(contains(o.err, "case a compares fields/fields_000009.csv, which its run did not write")) << o.err;
  EXPECT_FALSE(fs::exists(d / "baseline/manifest.json"));
  removeUnlessFailed(d);
}

}  // namespace
}  // namespace saw
