// The pieces of the resolved scene's JSON text: shortest round-trip numbers, escaped strings, colours,
// and an object emitted a key per line. Fixed formatting makes the text a function of the scene alone,
// so its hash identifies the run's inputs.
#pragma once

#include <string>

#include "sim/scene.h"

namespace saw::json {

std::string number(double v);         // the shortest text that reads back to v
std::string quoted(const std::string& s);
std::string colour(const Rgb& c);     // [r, g, b], each the shortest text of its float
std::string boolean(bool b);

// One JSON object, a key per line, keys indented by indent + 2 and the closing brace by indent.
class Object {
 public:
  Object(std::string& out, int indent) : out_(out), indent_(indent) { out_ += "{"; }
  // Starts the next member and returns the text to append its value to.
  std::string& key(const std::string& k);
  void close();
  int inner() const { return indent_ + 2; }

 private:
  std::string& out_;
  int indent_;
  bool first_ = true;
};

}  // namespace saw::json
