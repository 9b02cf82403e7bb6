#include "app/interchange/liggghts_dump.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "app/run/provenance.h"

namespace saw {
namespace {

class Lines {
 public:
  Lines(const std::string& text, const std::string& name) : in_(text), name_(name) {}
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  std::string need(const char* what) {
    std::string line;
    if (!next(line)) fail(std::string("the file ends where ") + what + " should be");
    return line;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(name_ + ":" + std::to_string(number_) + ": " + why);
  }

 private:
  std::istringstream in_;
  std::string name_;
  int number_ = 0;
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

template <class T>
bool parseNumber(const std::string& s, T& v) {
  if constexpr (std::is_floating_point_v<T>) {
    // strtod accepts what LAMMPS writes (1e-05, -0, inf is refused below).
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && !s.empty() && std::isfinite(v);
  } else {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
  }
}

template <class T>
T number(Lines& lines, const std::string& s, const char* what) {
  T v{};
  if (!parseNumber(s, v)) lines.fail(std::string("expected ") + what + ", found '" + s + "'");
  return v;
}

}  // namespace

std::vector<DumpFrame> parseDumpText(const std::string& text, const std::string& name) {
  Lines lines(text, name);
  std::vector<DumpFrame> frames;
  std::string line;
  while (lines.next(line)) {
    if (words(line).empty()) continue;
    if (line.rfind("ITEM: TIMESTEP", 0) != 0) lines.fail("expected 'ITEM: TIMESTEP', found '" + line + "'");
    DumpFrame f;
    f.file = name;
    f.step = number<long>(lines, lines.need("the time step"), "a time step (an integer)");
    if (lines.need("ITEM: NUMBER OF ATOMS").rfind("ITEM: NUMBER OF ATOMS", 0) != 0)
      lines.fail("expected 'ITEM: NUMBER OF ATOMS'");
    const long n = number<long>(lines, lines.need("the number of atoms"), "the number of atoms (an integer)");
    if (n < 0 || n > 100'000'000) lines.fail("the number of atoms must be from 0 to 1e8, found " + std::to_string(n));
    if (lines.need("ITEM: BOX BOUNDS").rfind("ITEM: BOX BOUNDS", 0) != 0) lines.fail("expected 'ITEM: BOX BOUNDS'");
    for (int k = 0; k < 3; ++k) lines.need("a box bounds line");
    const std::vector<std::string> head = words(lines.need("ITEM: ATOMS"));
    if (head.size() < 2 || head[0] != "ITEM:" || head[1] != "ATOMS") lines.fail("expected 'ITEM: ATOMS <columns>'");
    std::map<std::string, int> col;
    for (std::size_t k = 2; k < head.size(); ++k) col[head[k]] = static_cast<int>(k - 2);
    for (const char* must : {"id", "type", "x", "y", "z"})
      if (!col.count(must)) lines.fail(std::string("the ATOMS columns lack '") + must + "'");
    auto at = [&](const char* c) { return col.count(c) ? col[c] : -1; };
    const int cId = at("id"), cType = at("type");
    const int cPos[3] = {at("x"), at("y"), at("z")}, cVel[3] = {at("vx"), at("vy"), at("vz")},
              cOm[3] = {at("omegax"), at("omegay"), at("omegaz")};
    f.atoms.resize(static_cast<std::size_t>(n));
    for (DumpAtom& a : f.atoms) {
      const std::vector<std::string> w = words(lines.need("an atom row"));
      if (w.size() != col.size())
        lines.fail("expected " + std::to_string(col.size()) + " values, found " + std::to_string(w.size()));
      a.id = number<int>(lines, w[cId], "an atom id (an integer)");
      a.type = number<int>(lines, w[cType], "an atom type (an integer)");
      for (int c = 0; c < 3; ++c) {
        a.pos[c] = number<Real>(lines, w[cPos[c]], "a finite coordinate");
        if (cVel[c] >= 0) a.vel[c] = number<Real>(lines, w[cVel[c]], "a finite velocity");
        if (cOm[c] >= 0) a.omega[c] = number<Real>(lines, w[cOm[c]], "a finite angular velocity");
      }
    }
    std::sort(f.atoms.begin(), f.atoms.end(), [](const DumpAtom& a, const DumpAtom& b) { return a.id < b.id; });
    for (std::size_t k = 1; k < f.atoms.size(); ++k)
      if (f.atoms[k].id == f.atoms[k - 1].id)
        lines.fail("atom id " + std::to_string(f.atoms[k].id) + " appears twice in the frame of step " +
                   std::to_string(f.step));
    frames.push_back(std::move(f));
  }
  return frames;
}

std::vector<std::string> dumpFiles(const std::string& patternOrDir) {
  namespace fs = std::filesystem;
  std::string dir, prefix, suffix;
  if (fs::is_directory(patternOrDir)) {
    dir = patternOrDir;
    prefix = "dump.";
  } else {
    const fs::path p(patternOrDir);
    const std::string name = p.filename().string();
    const std::size_t star = name.find('*');
    if (star == std::string::npos) {
      if (!fs::is_regular_file(p)) throw std::runtime_error(patternOrDir + ": no such dump file or folder");
      return {patternOrDir};
    }
    if (name.find('*', star + 1) != std::string::npos)
      throw std::runtime_error(patternOrDir + ": a pattern may hold one '*' only");
    dir = p.has_parent_path() ? p.parent_path().string() : ".";
    prefix = name.substr(0, star);
    suffix = name.substr(star + 1);
  }
  std::vector<std::string> files;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (!e.is_regular_file() || n.size() < prefix.size() + suffix.size()) continue;
    if (n.compare(0, prefix.size(), prefix) != 0 || n.compare(n.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    if (n.size() > 4 && n.compare(n.size() - 4, 4, ".tmp") == 0) continue;
    files.push_back(e.path().string());
  }
  if (ec) throw std::runtime_error(dir + ": cannot list the folder: " + ec.message());
  if (files.empty()) throw std::runtime_error(patternOrDir + ": no dump files (" + prefix + "*" + suffix + ") there");
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<DumpFrame> readDumpFrames(const std::vector<std::string>& files) {
  std::map<long, DumpFrame> byStep;
  for (const std::string& f : files) {
    if (!std::filesystem::is_regular_file(f)) throw std::runtime_error(f + ": not a regular file");
    for (DumpFrame& fr : parseDumpText(readFileOrEmpty(f), f)) byStep[fr.step] = std::move(fr);
  }
  std::vector<DumpFrame> out;
  out.reserve(byStep.size());
  for (auto& [step, fr] : byStep) out.push_back(std::move(fr));
  return out;
}

}  // namespace saw
