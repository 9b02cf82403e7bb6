// The key reference printed from the key table (app/scene/scene_keys.h): docs/SCENES.md is
// `sawtooth keys --markdown`, and a test fails when the committed file differs from it.
#pragma once

#include <string>

namespace saw {

struct SceneKey;

// The reference as Markdown: a table per section with type, unit, allowed values, default and meaning.
std::string sceneKeysMarkdown();
// One line per key: path, Scene member, type, unit, allowed values, default (tab-separated, a header
// line first), for scripts and for reading in a terminal.
std::string sceneKeysText();

// The reference of another input file read with the key machinery (a regression suite,
// app/scene/regress_suite_reader.h; a sensitivity plan, app/scene/sensitivity_plan_reader.h): one table of every key with its path, type, allowed values and
// meaning, under a title and an introduction; and the same as tab-separated lines.
std::string inputKeysMarkdown(const SceneKey& root, const std::string& title, const std::string& intro);
std::string inputKeysText(const SceneKey& root);

}  // namespace saw
