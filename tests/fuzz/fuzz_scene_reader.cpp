// libFuzzer harness of the scene reader. The input is split at lines "%%%": the scene text, the text
// of the file it may include as `include: inc.yaml` (written next to it), then one --set override per
// line. Bad input must end in SceneError; any other exception, a crash, a leak or undefined behaviour
// is a finding.
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/scene/scene_reader.h"

namespace {

const std::string& workDir() {
  static const std::string dir = [] {
    char tmpl[] = "/tmp/sawtooth_fuzz_scene_XXXXXX";
    const char* d = mkdtemp(tmpl);
    if (!d) std::abort();
    return std::string(d);
  }();
  return dir;
}

std::vector<std::string> splitParts(const std::string& text) {
  std::vector<std::string> parts(1);
  std::size_t from = 0;
  while (from <= text.size()) {
    std::size_t end = text.find('\n', from);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(from, end - from);
    if (line == "%%%")
      parts.emplace_back();
    else
      parts.back() += line + "\n";
    from = end + 1;
  }
  return parts;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = splitParts(std::string(reinterpret_cast<const char*>(data), size));
  const std::string dir = workDir();
  {
    std::ofstream inc(dir + "/inc.yaml", std::ios::binary | std::ios::trunc);
    if (parts.size() > 1) inc << parts[1];
  }
  std::vector<std::string> overrides;
  for (std::size_t k = 2; k < parts.size(); ++k) {
    std::size_t from = 0;
    while (from < parts[k].size()) {
      const std::size_t end = parts[k].find('\n', from);
      overrides.push_back(parts[k].substr(from, end - from));
      from = end + 1;
    }
  }
  try {
    const saw::Scene s = saw::readSceneFromString(parts[0], dir + "/main.yaml", overrides);
    (void)saw::resolvedSceneJson(s);
  } catch (const saw::SceneError&) {
  }
  return 0;
}
