// The guards between untrusted scene text and the YAML parser: which files may be read as a scene or
// an `include:` (regular files up to kMaxSceneFileBytes), and how big a parsed document may be
// (kMaxYamlNodes nodes, kMaxCollectionEntries entries in one list or map). A scene is a few
// kilobytes with a few hundred nodes, so the limits only stop input that would take gigabytes of
// memory in yaml-cpp (about 120 bytes per node). docs/LIMITS.md lists them; lifting one means
// changing the constant here and rebuilding.
#pragma once

#include <cstddef>
#include <string>

namespace YAML {
class Node;  // yaml-cpp's: the callers of loadYamlDocument, all in app/scene, include <yaml-cpp/yaml.h>
}

namespace saw {

inline constexpr std::size_t kMaxSceneFileBytes = 4u << 20;  // 4 MiB
inline constexpr long kMaxYamlNodes = 100000;                // scalars, lists and maps in one document
inline constexpr long kMaxCollectionEntries = 10000;         // elements of one list, pairs of one map
inline constexpr int kMaxIncludeDepth = 16;                  // nested `include:` files

// Reads a scene (or included) file into out. Returns an empty string on success, otherwise why it
// was refused: "is a directory", "is not a regular file (a character device)", "is N bytes, above
// the 4 MiB limit of a scene file", "cannot open it: <reason>".
std::string readSceneFile(const std::string& path, std::string& out);

// Walks the YAML events of text's first document (without building nodes) and throws SceneError
// naming displayName and the position when a list or map has more than kMaxCollectionEntries entries
// or the document more than kMaxYamlNodes nodes. A syntax error is left to the caller's YAML::Load
// (YAML::ParserException propagates).
void checkYamlSize(const std::string& text, const std::string& displayName);

// checkYamlSize, then the document: every YAML file the program reads (scenes, sweep blocks, suites,
// study plans) goes through here, so each has the same limits and the same syntax-error message (SceneError
// naming displayName, line and column).
YAML::Node loadYamlDocument(const std::string& text, const std::string& displayName);

}  // namespace saw
