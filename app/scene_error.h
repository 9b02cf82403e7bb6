// Bad scene input: the one exception type the reader throws. It carries where (file, 1-based line and
// column from yaml-cpp's Mark; line 0 when there is no position, e.g. a --set override or a built-in
// default), which key, what was expected and what was found. main() catches it and exits with code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace saw {

struct SceneError : std::runtime_error {
  std::string file;     // "scenes/x.yaml", or "--set 'solver.dt=-1'" for an override
  int line = 0;         // 1-based; 0: no position
  int column = 0;       // 1-based; 0: no position
  std::string keyPath;  // "species[1].restitution"; empty for file-level errors
  std::string expected; // "a number in (0, 1]"
  std::string found;    // as shown: a quoted scalar "'1.3'", or "a map", "nothing"
  std::string note;     // optional tail: "did you mean 'teeth'?"

  SceneError(std::string file_, int line_, int column_, std::string keyPath_, std::string expected_,
             std::string found_, std::string note_ = {})
      : std::runtime_error(format(file_, line_, column_, keyPath_, expected_, found_, note_)),
        file(std::move(file_)),
        line(line_),
        column(column_),
        keyPath(std::move(keyPath_)),
        expected(std::move(expected_)),
        found(std::move(found_)),
        note(std::move(note_)) {}

  // "scenes/x.yaml:12:5: species[1].restitution: expected a number in (0, 1], found '1.3'"
  static std::string format(const std::string& file, int line, int column, const std::string& keyPath,
                            const std::string& expected, const std::string& found,
                            const std::string& note) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
    s += ": ";
    if (!keyPath.empty()) s += keyPath + ": ";
    s += "expected " + expected + ", found " + found;
    if (!note.empty()) s += "; " + note;
    return s;
  }
};

}  // namespace saw
