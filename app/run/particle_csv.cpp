#include "app/run/particle_csv.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace saw {

const std::array<const char*, 14> kParticleCsvColumns = {"id", "species", "x",  "y",  "z",      "vx",         "vy",
                                                         "vz", "wx",      "wy", "wz", "radius", "species_id", "t"};

ParticleCsvError::ParticleCsvError(std::string file_, int line_, int column_, std::string field_,
                                   std::string expected_, std::string found_)
    : std::runtime_error(format(file_, line_, column_, field_, expected_, found_)),
      file(std::move(file_)),
      line(line_),
      column(column_),
      field(std::move(field_)),
      expected(std::move(expected_)),
      found(std::move(found_)) {}

std::string ParticleCsvError::format(const std::string& file, int line, int column, const std::string& field,
                                     const std::string& expected, const std::string& found) {
  std::string s = file;
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
    if (column > 0) {
      s += ':';
      s += std::to_string(column);
    }
  }
  s += ": ";
  if (!field.empty()) {
    s += field;
    s += ": ";
  }
  s += "expected ";
  s += expected;
  s += ", found ";
  s += found;
  return s;
}

namespace {

std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 60;  // a whole garbage line is not helpful in a message
  std::string t(s.substr(0, kMax));
  if (s.size() > kMax) t += "...";
  return "'" + t + "'";
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t from = 0;
  while (true) {
    const std::size_t comma = line.find(',', from);
    std::string_view f = line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from);
    while (!f.empty() && f.front() == ' ') f.remove_prefix(1);
    while (!f.empty() && f.back() == ' ') f.remove_suffix(1);
    out.push_back(f);
    if (comma == std::string_view::npos) return out;
    from = comma + 1;
  }
}

std::string joinColumns(std::size_t n) {
  std::string s;
  for (std::size_t k = 0; k < n; ++k) s += std::string(k ? "," : "") + kParticleCsvColumns[k];
  return s;
}

[[noreturn]] void throwCsvError(const std::string& file, int line, int column, const std::string& field,
                                const std::string& expected, const std::string& found) {
  throw ParticleCsvError(file, line, column, field, expected, found);
}

class Parser {
 public:
  Parser(const std::string& file, const std::vector<std::string>& species) : file_(file), species_(species) {}

  [[noreturn]] void fail(int line, std::size_t field, const std::string& column, const std::string& expected,
                         const std::string& found) const {
    throwCsvError(file_, line, field == std::string::npos ? 0 : static_cast<int>(field) + 1, column, expected, found);
  }

  int integer(std::string_view f, int line, std::size_t k, const std::string& column) const {
    int v = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || ec != std::errc() || end != f.data() + f.size())
      fail(line, k, column, "an integer", quoted(f));
    return v;
  }

  Real real(std::string_view f, int line, std::size_t k, const std::string& column) const {
    // strtod on a NUL-terminated copy: from_chars for doubles is not in every libstdc++ this builds with.
    const std::string s(f);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size()) fail(line, k, column, "a number", quoted(f));
    if (!std::isfinite(v)) fail(line, k, column, "a finite number", quoted(f));
    return v;
  }

  int speciesIndex(std::string_view name, int line) const {
    for (std::size_t k = 0; k < species_.size(); ++k)
      if (species_[k] == name) return static_cast<int>(k);
    // An index in the species column (hand-made files) is accepted when it names a species.
    int v = -1;
    const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), v);
    if (!name.empty() && ec == std::errc() && end == name.data() + name.size() && v >= 0 &&
        v < static_cast<int>(species_.size()))
      return v;
    std::string names;
    for (const std::string& s : species_) names += (names.empty() ? "" : ", ") + s;
    fail(line, 1, "species", "a species of the scene (" + names + ")", quoted(name));
  }

  const std::string& file_;
  const std::vector<std::string>& species_;
};

}  // namespace

ParticleCsv parseParticleCsv(std::string_view text, const std::string& file,
                             const std::vector<std::string>& speciesNames) {
  const Parser P(file, speciesNames);
  ParticleCsv out;
  out.file = file;
  // Every line the writer emits ends in a newline: text after the last one is a row cut short.
  if (!text.empty() && text.back() != '\n') {
    const std::size_t lastStart = text.rfind('\n') == std::string_view::npos ? 0 : text.rfind('\n') + 1;
    int line = 1;
    for (std::size_t k = 0; k < lastStart; ++k) line += text[k] == '\n';
    P.fail(line, std::string::npos, "", "a complete last line ending in a newline",
           "a truncated line " + quoted(text.substr(lastStart)));
  }
  std::map<int, int> lineOfId;
  std::string firstTime;  // the t field of the first row, as written
  std::size_t from = 0;
  int line = 0;
  while (from < text.size()) {
    const std::size_t nl = text.find('\n', from);
    std::string_view l = text.substr(from, nl - from);
    from = nl + 1;
    ++line;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    if (l.empty() || l.front() == '#') continue;
    const std::vector<std::string_view> f = splitFields(l);

    // Header: the 11 base columns, then radius and species_id if present, then anything later writers add.
    if (out.columns.empty()) {
      for (std::string_view c : f) out.columns.emplace_back(c);
      for (std::size_t k = 0; k < kParticleCsvColumns.size() && k < f.size(); ++k) {
        if (f[k] == kParticleCsvColumns[k]) continue;
        if (k < kParticleCsvBaseColumns || f[k] == "radius" || f[k] == "species_id" || f[k] == "t")
          P.fail(line, k, "header", "the header " + joinColumns(kParticleCsvColumns.size()) + " (radius, "
                 "species_id and t optional)", "column " + quoted(f[k]) + " where " + kParticleCsvColumns[k] + " belongs");
        break;
      }
      if (f.size() < kParticleCsvBaseColumns)
        P.fail(line, std::string::npos, "header",
               "the header " + joinColumns(kParticleCsvBaseColumns) + "[,radius,species_id[,t]]", quoted(l));
      out.hasRadius = f.size() > 11 && f[11] == "radius";
      out.hasSpeciesId = out.hasRadius && f.size() > 12 && f[12] == "species_id";
      out.hasTime = out.hasSpeciesId && f.size() > 13 && f[13] == "t";
      continue;
    }

    // A row: as many fields as the header names, each of its column's type.
    if (f.size() != out.columns.size())
      P.fail(line, std::string::npos, "", std::to_string(out.columns.size()) + " fields as in the header",
             std::to_string(f.size()) + " fields");
    ParticleRow r;
    r.line = line;
    r.id = P.integer(f[0], line, 0, "id");
    r.species = std::string(f[1]);
    for (int c = 0; c < 3; ++c) {
      r.pos[c] = P.real(f[2 + c], line, 2 + c, kParticleCsvColumns[2 + c]);
      r.vel[c] = P.real(f[5 + c], line, 5 + c, kParticleCsvColumns[5 + c]);
      r.omega[c] = P.real(f[8 + c], line, 8 + c, kParticleCsvColumns[8 + c]);
    }
    if (out.hasRadius) {
      r.radius = P.real(f[11], line, 11, "radius");
      if (!(r.radius > 0)) P.fail(line, 11, "radius", "a positive radius [m]", quoted(f[11]));
    }
    if (out.hasSpeciesId) {
      r.speciesId = P.integer(f[12], line, 12, "species_id");
      if (r.speciesId < 0) P.fail(line, 12, "species_id", "an index >= 0", quoted(f[12]));
    }
    if (out.hasTime) {
      const Real t = P.real(f[13], line, 13, "t");
      // One state, one time: a file whose rows disagree was pieced together from several states.
      if (out.rows.empty()) out.time = t, firstTime = std::string(f[13]);
      else if (t != out.time)
        P.fail(line, 13, "t", "the same time on every row (" + quoted(firstTime) + " on line " +
               std::to_string(out.rows.front().line) + ")", quoted(f[13]));
    }
    if (!speciesNames.empty()) {
      const int k = P.speciesIndex(f[1], line);
      if (out.hasSpeciesId && r.speciesId != k)
        P.fail(line, 12, "species_id", "the index of species " + quoted(f[1]) + ", " + std::to_string(k),
               quoted(f[12]));
      r.speciesId = k;
    }
    if (const auto [it, fresh] = lineOfId.emplace(r.id, line); !fresh)
      P.fail(line, 0, "id", "an id not used before", "id " + std::to_string(r.id) + ", already on line " +
             std::to_string(it->second));
    out.rows.push_back(std::move(r));
  }
  if (out.columns.empty())
    P.fail(0, std::string::npos, "", "the header " + joinColumns(kParticleCsvColumns.size()), "an empty file");
  return out;
}

ParticleCsv readParticleCsv(const std::string& path, const std::vector<std::string>& speciesNames) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwCsvError(path, 0, 0, "", "a readable particle state file", std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parseParticleCsv(text.str(), path, speciesNames);
}

std::string particleCsvText(const std::vector<ParticleRow>& rows, Real time) {
  const bool withTime = std::isfinite(time);
  std::string out = joinColumns(kParticleCsvColumns.size() - (withTime ? 0 : 1)) + "\n";
  char timeField[40] = "";
  if (withTime) std::snprintf(timeField, sizeof timeField, ",%.17g", time);
  out.reserve(out.size() + rows.size() * 280);
  char buf[640];
  for (const ParticleRow& r : rows) {
    std::snprintf(buf, sizeof buf, "%d,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d%s\n", r.id,
                  r.species.c_str(), r.pos[0], r.pos[1], r.pos[2], r.vel[0], r.vel[1], r.vel[2], r.omega[0], r.omega[1],
                  r.omega[2], r.radius, r.speciesId, timeField);
    out += buf;
  }
  return out;
}

}  // namespace saw
