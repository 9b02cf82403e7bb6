// The agreement rule of `sawtooth validate liggghts`, fixed before any result was seen: two codes agree on
// a quantity when the difference of their means is at most twice the standard error of that difference
// plus a model tolerance stated (and justified) with the quantity,
//     |m_S - m_L| <= 2 sqrt(SE_S^2 + SE_L^2) + tol.
// A deterministic measurement (one impact) has SE 0; a quantity measured over seeds needs >= 2 seeds in
// each code for an SE, else the verdict is "inconclusive".
#pragma once

#include <string>
#include <vector>

namespace saw {

struct Estimate {
  double mean = 0, se = 0;
  int n = 0;                  // seeds; 0: no value
  bool deterministic = false; // one exact measurement: SE 0 by construction
};

// Mean and standard error of the finite values (n < 2: SE NaN).
Estimate estimateOf(const std::vector<double>& values);
Estimate exactValue(double v);

struct Agreement {
  double difference = 0;  // a - b
  double seDifference = 0, tolerance = 0, bound = 0;  // bound = 2 SE + tolerance
  std::string verdict;    // "agrees", "differs" or "inconclusive"
};

Agreement agreementOf(const Estimate& a, const Estimate& b, double tolerance);

}  // namespace saw
