// The claims of scenes/claims.yaml measured from the figure runs: per run, the values each claim's
// statistic needs (t90, growth, <Δx_cm>_t, <q>_t, the κ and μ lines, the exit flow's halves); over
// seeds, the quantities the rules read (app/report/statistics). What a claim measures is data; its
// verdict is judgeClaim's.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/report/claims.h"
#include "app/studies/figures_plan.h"

namespace saw {

// The window a measurement averages over: each sweep's main window ([average_from, end]) or its
// sweep.early_window, the window of shorter runs, whose numbers the report shows beside the main ones.
enum class ClaimWindow { main, early };

// A claim's measurement: the quantities its rule reads and the others it shows, the per-seed values
// behind each (a slope's are its points' <q>_t), and one line for people.
struct ClaimMeasurement {
  ClaimQuantities quantities;
  std::vector<std::pair<std::string, std::vector<double>>> samples;
  std::string measured;
  ClaimWindow window = ClaimWindow::main;
  std::string windowText;  // "[15 s, end]", "[4 s, 8 s]"
};

// A sweep's window as the report writes it: "[15 s, end]" (main), "[4 s, 8 s]" (early; "" without one).
std::string windowText(const FigureSweep& s, ClaimWindow w);

// Every claim the context's sweeps measure over the window, by claim id (a claim whose sweeps are absent
// is left out). Over the early window: the claims of the sweeps that have one, each run read as if it
// ended with that window (t90 timed to its level within it), but the exit flow, which has none.
std::map<std::string, ClaimMeasurement> measureClaims(const FiguresContext& ctx, ClaimWindow w = ClaimWindow::main);

// A claim as a report shows it: the paper's claim, what was measured and the rule's judgement.
struct ClaimResult {
  const PaperClaim* claim = nullptr;
  ClaimMeasurement measurement;
  ClaimJudgement judgement;
  std::string note;  // why it is not measured, where it is not
  // Over the early window, where its sweeps have one: the same rule on the same runs' earlier window.
  std::optional<ClaimMeasurement> early;
  ClaimJudgement earlyJudgement;
};

// Every claim of the file, in its order, judged on the measurements (a claim measured elsewhere or not
// at all: not_measured, with a note), and on the early-window measurements where there are some.
std::vector<ClaimResult> judgeClaims(const ClaimsFile& file, const std::map<std::string, ClaimMeasurement>& measured,
                                     const std::map<std::string, ClaimMeasurement>& early = {});

// How far q still rises over a sweep's main window: the least-squares slope of each completed run's q(t)
// there times the window's length, the mean over runs [points]. A window on the plateau rises by a few
// points at most (the scatter of q); more says that the runs end before q saturates.
double riseOverWindow(const FigureSweep& s);

// Per run of the closed-gate scenes: q near t = 0 (mean over [0, 0.2 s]) and t90, the time at which the
// 0.5 s running mean of q first reaches 90 % of the way from there to qStat. NaN where not reached.
struct Growth {
  double q0 = kNotANumber, tSat = kNotANumber;
};
Growth growthOf(const std::vector<double>& t, const std::vector<double>& q, double qStat);

// One continuous run's halves of [t0, end]: exit rates r1, r2, the rate over both, and the change of the
// mean of q_exit_window from the first half to the second (NaN without that column).
struct ExitHalves {
  bool valid = false;
  double r1 = kNotANumber, r2 = kNotANumber, rate = kNotANumber, dq = kNotANumber;
};
ExitHalves exitHalves(const std::vector<double>& t, const std::vector<double>& exited,
                      const std::vector<double>& qWindow, double t0);

}  // namespace saw
