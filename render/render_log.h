// The log sink render modules report through (encoder fallback, skipped frames, files written).
// Nothing in render/ prints; the caller decides where messages go.
#pragma once

#include <functional>
#include <string>

namespace saw {

using RenderLog = std::function<void(const std::string&)>;

}  // namespace saw
