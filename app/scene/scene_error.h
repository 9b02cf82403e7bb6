// Bad scene input: the one exception type the reader throws. It carries where (file, 1-based line and
// column from yaml-cpp's Mark; line 0 when there is no position, e.g. a --set override or a built-in
// default), which key, what was expected and what was found. main() catches it and exits with code 2.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace saw {

// Text from the input as it appears in a message: at most maxBytes bytes (cut at a UTF-8 character
// boundary), then "… (N bytes)", so that a 50 MB scalar gives a one-line message. A quoted "'value'"
// keeps its closing quote.
inline std::string clipForMessage(const std::string& s, std::size_t maxBytes = 80) {
  const bool quoted = s.size() >= 2 && s.front() == '\'' && s.back() == '\'';
  const std::size_t inner = quoted ? s.size() - 2 : s.size();
  if (inner <= maxBytes) return s;
  std::size_t cut = maxBytes;
  const std::size_t from = quoted ? 1 : 0;
  while (cut > 0 && (static_cast<unsigned char>(s[from + cut]) & 0xC0) == 0x80) --cut;
  const std::string head = s.substr(from, cut);
  const std::string size = " (" + std::to_string(inner) + " bytes)";
  return quoted ? "'" + head + "\u2026'" + size : head + "\u2026" + size;
}

struct SceneError : std::runtime_error {
  std::string file;     // "scenes/x.yaml", or "--set 'solver.dt=-1'" for an override
  int line = 0;         // 1-based; 0: no position
  int column = 0;       // 1-based; 0: no position
  std::string keyPath;  // "species[1].restitution"; empty for file-level errors
  std::string expected; // "a number in (0, 1]"
  std::string found;    // as shown: a quoted scalar "'1.3'", or "a map", "nothing"
  std::string note;     // optional tail: "did you mean 'teeth'?"

  // Input text is clipped (clipForMessage): a path or key path to a few hundred bytes, a found value to 80.
  SceneError(const std::string& file_, int line_, int column_, const std::string& keyPath_,
             const std::string& expected_, const std::string& found_, const std::string& note_ = {})
      : SceneError(Fields{clipForMessage(file_, 300), line_, column_, clipForMessage(keyPath_, 120),
                          clipForMessage(expected_, 400), clipForMessage(found_), clipForMessage(note_, 1000)}) {}

  // "scenes/x.yaml:12:5: species[1].restitution: expected a number in (0, 1], found '1.3'"
  static std::string format(const std::string& file, int line, int column, const std::string& keyPath,
                            const std::string& expected, const std::string& found,
                            const std::string& note) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string temporaries.
    std::string s = file;
    if (line > 0) s.append(":").append(std::to_string(line)).append(":").append(std::to_string(column));
    s.append(": ");
    if (!keyPath.empty()) s.append(keyPath).append(": ");
    s.append("expected ").append(expected).append(", found ").append(found);
    if (!note.empty()) s.append("; ").append(note);
    return s;
  }

 private:
  struct Fields {
    std::string file;
    int line, column;
    std::string keyPath, expected, found, note;
  };
  explicit SceneError(Fields f)
      : std::runtime_error(format(f.file, f.line, f.column, f.keyPath, f.expected, f.found, f.note)),
        file(std::move(f.file)),
        line(f.line),
        column(f.column),
        keyPath(std::move(f.keyPath)),
        expected(std::move(f.expected)),
        found(std::move(f.found)),
        note(std::move(f.note)) {}
};

}  // namespace saw
