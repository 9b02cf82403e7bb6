// `sawtooth keys [--markdown]`: the reference of every scene key, from the reader's key table.
#pragma once

#include <string>
#include <vector>

namespace saw {

// Prints one tab-separated line per key, or with --markdown the text of docs/SCENES.md.
int runKeysCommand(const std::vector<std::string>& args);

}  // namespace saw
