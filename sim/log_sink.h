// sim/ never prints: it reports through a sink the caller passes (the app prints, tests collect).
#pragma once

#include <functional>
#include <string_view>

namespace saw {

enum class LogLevel { Info, Warning, Error };
using LogSink = std::function<void(LogLevel, std::string_view)>;

}  // namespace saw
