// `sawtooth run SCENE.yaml [--out DIR] [--set k=v]... [--no-render] [--quiet]` and
// `sawtooth check SCENE.yaml [--set k=v]...`.
// Exit codes: 0 done, 2 bad input (nothing written), 3 numerical abort (outputs valid up to that time),
// 130/143 stopped by SIGINT/SIGTERM (outputs valid up to that time).
#pragma once

#include <string>
#include <vector>

namespace saw {

int runRunCommand(const std::vector<std::string>& args);
int runCheckCommand(const std::vector<std::string>& args);

// Shared by run and check: the stability table and derived quantities, one line each.
struct Scene;
class World;
std::string describeDerived(const Scene& scene, const World& world);

}  // namespace saw
