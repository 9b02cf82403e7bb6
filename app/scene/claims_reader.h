// Reading scenes/claims.yaml into a ClaimsFile (app/report/claims.h) with the scene reader's machinery:
// file:line:column errors naming the key path, what was expected and what was found, "did you mean" for a
// misspelt key or word, each key once, and no key left unread. Throws SceneError.
#pragma once

#include <string>

#include "app/report/claims.h"

namespace saw {

ClaimsFile readClaimsFile(const std::string& path);
ClaimsFile readClaimsFromString(const std::string& text, const std::string& displayName);

// scenes/claims.yaml of the source tree (or of the working directory's scenes/ when it has one).
std::string defaultClaimsPath();

}  // namespace saw
