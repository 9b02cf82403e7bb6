#include "app/tools/keys_command.h"

#include <cstdio>
#include <stdexcept>

#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/cli/usage_error.h"
#include "app/scene/claims_reader.h"
#include "app/scene/regress_suite_reader.h"
#include "app/scene/sensitivity_plan_reader.h"
#include "app/scene/scene_keys_reference.h"

namespace saw {

int runKeysCommand(const std::vector<std::string>& rawArgs) {
  CliArgs args;
  try {
    args = parseCliArgs(rawArgs, {}, {"--markdown", "--regress", "--sensitivity", "--claims"});
    if (!args.positional.empty()) throw std::invalid_argument("unexpected argument '" + args.positional[0] + "'");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (args.has("--regress") + args.has("--sensitivity") + args.has("--claims") > 1)
    throw UsageError("--regress, --sensitivity and --claims exclude each other");
  const bool md = args.has("--markdown");
  const std::string text = args.has("--regress")       ? (md ? regressSuiteKeysMarkdown() : inputKeysText(regressSuiteKeys()))
                           : args.has("--sensitivity") ? (md ? sensitivityPlanKeysMarkdown()
                                                             : inputKeysText(sensitivityPlanKeys()))
                           : args.has("--claims")      ? (md ? claimsFileKeysMarkdown() : inputKeysText(claimsFileKeys()))
                           : md                        ? sceneKeysMarkdown()
                                                       : sceneKeysText();
  std::fwrite(text.data(), 1, text.size(), stdout);
  return kExitOk;
}

}  // namespace saw
