// Reading scenes/claims.yaml into a ClaimsFile (app/report/claims.h) with the scene reader's machinery:
// the file's keys are a key table (claimsFileKeys; `sawtooth keys --claims` lists them and
// docs/CLAIMS_FILE.md is their reference), so errors give file:line:column, the key path, what was
// expected and what was found, "did you mean" for a misspelt key or word, each key once, and no key
// left unread. Throws SceneError.
#pragma once

#include <string>

#include "app/report/claims.h"
#include "app/scene/scene_keys.h"

namespace saw {

ClaimsFile readClaimsFile(const std::string& path);
ClaimsFile readClaimsFromString(const std::string& text, const std::string& displayName);

// The claims file's key table, and its reference (docs/CLAIMS_FILE.md).
const SceneKey& claimsFileKeys();
std::string claimsFileKeysMarkdown();

// scenes/claims.yaml of the source tree (or of the working directory's scenes/ when it has one).
std::string defaultClaimsPath();

}  // namespace saw
