// `sawtooth validate liggghts`: the cross-validation of Sawtooth against LIGGGHTS on matched physics
// (impacts, oblique rebound, settled bed, q(t) and dx_cm(t) of shaken beds, speed) and its report
// docs/VALIDATION.md. Resumable: finished runs in both codes are reused by their scene hash.
#pragma once

#include <string>
#include <vector>

namespace saw {

int runValidateCommand(const std::vector<std::string>& args);

}  // namespace saw
