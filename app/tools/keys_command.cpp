#include "app/tools/keys_command.h"

#include <cstdio>
#include <stdexcept>

#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/cli/usage_error.h"
#include "app/scene/regress_suite_reader.h"
#include "app/scene/scene_keys_reference.h"

namespace saw {

int runKeysCommand(const std::vector<std::string>& rawArgs) {
  CliArgs args;
  try {
    args = parseCliArgs(rawArgs, {}, {"--markdown", "--regress"});
    if (!args.positional.empty()) throw std::invalid_argument("unexpected argument '" + args.positional[0] + "'");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const bool md = args.has("--markdown");
  const std::string text = !args.has("--regress") ? (md ? sceneKeysMarkdown() : sceneKeysText())
                           : md ? regressSuiteKeysMarkdown()
                                : inputKeysText(regressSuiteKeys());
  std::fwrite(text.data(), 1, text.size(), stdout);
  return kExitOk;
}

}  // namespace saw
