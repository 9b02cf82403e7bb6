#include "app/tools/keys_command.h"

#include <cstdio>
#include <stdexcept>

#include "app/cli/cli_args.h"
#include "app/cli/usage_error.h"
#include "app/scene/scene_keys_reference.h"

namespace saw {

int runKeysCommand(const std::vector<std::string>& rawArgs) {
  CliArgs args;
  try {
    args = parseCliArgs(rawArgs, {}, {"--markdown"});
    if (!args.positional.empty()) throw std::invalid_argument("unexpected argument '" + args.positional[0] + "'");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const std::string text = args.has("--markdown") ? sceneKeysMarkdown() : sceneKeysText();
  std::fwrite(text.data(), 1, text.size(), stdout);
  return 0;
}

}  // namespace saw
