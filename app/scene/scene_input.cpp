#include "app/scene/scene_input.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "app/scene/scene_error.h"

namespace saw {

namespace {

std::string kindOf(std::filesystem::file_type t) {
  using std::filesystem::file_type;
  switch (t) {
    case file_type::character: return "a character device";
    case file_type::block: return "a block device";
    case file_type::fifo: return "a named pipe";
    case file_type::socket: return "a socket";
    default: return "not a plain file";
  }
}

// Counts nodes and collection entries as the parser reports them; throws at the first excess, so the
// walk stops long before a huge list is through.
class SizeCounter : public YAML::EventHandler {
 public:
  explicit SizeCounter(const std::string& display) : display_(display) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override {
    node(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(m);
    open_.push_back({m, false, 0});
  }
  void OnSequenceEnd() override { open_.pop_back(); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
    open_.push_back({m, true, 0});
  }
  void OnMapEnd() override { open_.pop_back(); }

 private:
  struct Open {
    YAML::Mark mark;
    bool isMap;
    long children;  // keys and values for a map
  };

  void node(const YAML::Mark& m) {
    if (++nodes_ > kMaxYamlNodes)
      fail(m, "a document of at most " + std::to_string(kMaxYamlNodes) + " values",
           "more (a scene has a few hundred)");
    if (open_.empty()) return;
    Open& o = open_.back();
    const long entries = o.isMap ? (++o.children + 1) / 2 : ++o.children;
    if (entries > kMaxCollectionEntries)
      fail(o.mark,
           std::string("a ") + (o.isMap ? "map" : "list") + " of at most " +
               std::to_string(kMaxCollectionEntries) + " entries",
           std::string("a longer ") + (o.isMap ? "map" : "list"));
  }

  [[noreturn]] void fail(const YAML::Mark& m, const std::string& expected, const std::string& found) const {
    const bool pos = !m.is_null();
    throw SceneError(display_, pos ? m.line + 1 : 0, pos ? m.column + 1 : 0, "", expected, found,
                     "see docs/LIMITS.md");
  }

  const std::string& display_;
  std::vector<Open> open_;
  long nodes_ = 0;
};

}  // namespace

std::string readSceneFile(const std::string& path, std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return "cannot open it: no such file or directory";
  if (ec) return "cannot open it: " + ec.message();
  if (st.type() == fs::file_type::directory) return "is a directory";
  if (st.type() != fs::file_type::regular) return "is not a regular file (" + kindOf(st.type()) + ")";
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::string("cannot open it: ") + std::strerror(errno);
  // Read at most one chunk past the limit: the size on disk can be wrong (/proc) or change meanwhile.
  std::string text;
  char chunk[65536];
  while (text.size() <= kMaxSceneFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return std::string("cannot read it: ") + std::strerror(errno);
  if (text.size() > kMaxSceneFileBytes) {
    const auto onDisk = fs::file_size(path, ec);
    return "is " + (ec ? std::string("more than ") + std::to_string(kMaxSceneFileBytes) : std::to_string(onDisk)) +
           " bytes, above the " + std::to_string(kMaxSceneFileBytes >> 20) +
           " MiB limit of a scene file (scenes are kilobytes; see docs/LIMITS.md)";
  }
  out = std::move(text);
  return {};
}

void checkYamlSize(const std::string& text, const std::string& displayName) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  SizeCounter counter(displayName);
  parser.HandleNextDocument(counter);
}

YAML::Node loadYamlDocument(const std::string& text, const std::string& displayName) {
  try {
    checkYamlSize(text, displayName);
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SceneError(displayName, e.mark.line + 1, e.mark.column + 1, "", "valid YAML", "a syntax error", e.msg);
  }
}

}  // namespace saw
