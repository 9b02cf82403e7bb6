// The key reference printed from the key table (app/scene/scene_keys.h): docs/SCENES.md is
// `sawtooth keys --markdown`, and a test fails when the committed file differs from it.
#pragma once

#include <string>

namespace saw {

// The reference as Markdown: a table per section with type, unit, allowed values, default and meaning.
std::string sceneKeysMarkdown();
// One line per key: path, Scene member, type, unit, allowed values, default (tab-separated, a header
// line first), for scripts and for reading in a terminal.
std::string sceneKeysText();

}  // namespace saw
