// `sawtooth bench --against liggghts` (app/tools/bench_against.h): its command line, and a small real
// comparison with Debian's LIGGGHTS whose printed rates are checked against LIGGGHTS' own logs and whose
// medians and ratios are recomputed here. The LIGGGHTS run is skipped, saying so, where liggghts is not
// installed (its suite name keeps it out of the sanitizer build, as the other LIGGGHTS runs).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace saw {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Outcome sawtooth(const std::string& args, const fs::path& dir) {
  fs::create_directories(dir);
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  const std::string cmd = std::string("'") + SAWTOOTH_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "' </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

fs::path scratch(const std::string& tag) {
  return fs::temp_directory_path() / ("sawtooth_bench_against_" + tag + "_" + std::to_string(getpid()));
}

TEST(BenchAgainst, RefusesAnotherPeerAndItsOptionsWithoutIt) {
  const fs::path dir = scratch("usage");
  const Outcome peer = sawtooth("bench --against lammps", dir);
  EXPECT_EQ(peer.code, 2);
  EXPECT_NE(peer.err.find("--against expects liggghts, found 'lammps'"), std::string::npos) << peer.err;
  const Outcome rounds = sawtooth("bench --rounds 2", dir);
  EXPECT_EQ(rounds.code, 2);
  EXPECT_NE(rounds.err.find("--rounds needs --against liggghts"), std::string::npos) << rounds.err;
  const Outcome threads = sawtooth("bench --against liggghts --threads 2", dir);
  EXPECT_EQ(threads.code, 2);
  EXPECT_NE(threads.err.find("--threads is not an option of --against liggghts"), std::string::npos) << threads.err;
  fs::remove_all(dir);
}

// LIGGGHTS' "Loop time of T on P procs for S steps with N atoms": N S / T.
double loopRate(const std::string& log) {
  const std::size_t at = log.rfind("Loop time of ");
  if (at == std::string::npos) return NAN;
  double t = 0;
  int procs = 0;
  long steps = 0, atoms = 0;
  if (std::sscanf(log.c_str() + at, "Loop time of %lf on %d procs for %ld steps with %ld atoms", &t, &procs, &steps,
                  &atoms) != 4)
    return NAN;
  return static_cast<double>(atoms) * static_cast<double>(steps) / t;
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

TEST(LiggghtsRun, BenchAgainstLiggghtsPrintsEveryRoundItsMediansAndRatios) {
  if (std::system("command -v liggghts >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "liggghts is not on PATH (Debian: apt-get install liggghts)";
  const fs::path dir = scratch("run");
  const Outcome o = sawtooth("bench --against liggghts --sizes 200 --steps 300 --rounds 3 --json --out '" +
                                 (dir / "bench").string() + "'",
                             dir);
  ASSERT_EQ(o.code, 0) << o.err;
  const nlohmann::json j = nlohmann::json::parse(o.out);
  ASSERT_EQ(j["rows"].size(), 4u) << o.out;  // three rounds and the medians
  std::vector<double> lig1, saw1;
  for (int k = 0; k < 3; ++k) {
    const nlohmann::json& r = j["rows"][k];
    EXPECT_EQ(r["n"].get<double>(), 200);
    EXPECT_EQ(r["round"].get<std::string>(), std::to_string(k + 1));
    // The printed LIGGGHTS rate is the one its own log of that round gives (in millions).
    const double fromLog = loopRate(slurp(dir / "bench/speed/N200" / ("log.speed1." + std::to_string(k + 1))));
    ASSERT_TRUE(std::isfinite(fromLog));
    EXPECT_NEAR(r["liggghts_1_rank"].get<double>(), fromLog / 1e6, 1e-9 * fromLog);
    const double s1 = r["sawtooth_1_thread"].get<double>();
    EXPECT_GT(s1, 0);
    EXPECT_NEAR(r["ratio_1_core"].get<double>(), s1 / r["liggghts_1_rank"].get<double>(), 1e-12 * s1);
    lig1.push_back(r["liggghts_1_rank"].get<double>());
    saw1.push_back(s1);
  }
  const nlohmann::json& m = j["rows"][3];
  EXPECT_EQ(m["round"].get<std::string>(), "median");
  EXPECT_NEAR(m["liggghts_1_rank"].get<double>(), medianOf(lig1), 1e-12 * medianOf(lig1));
  EXPECT_NEAR(m["sawtooth_1_thread"].get<double>(), medianOf(saw1), 1e-12 * medianOf(saw1));
  // The scene LIGGGHTS ran is the bench scene's export, at the size asked for.
  EXPECT_TRUE(fs::exists(dir / "bench/speed/N200/in.sawtooth"));
  EXPECT_TRUE(fs::exists(dir / "bench/bench_scene.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace saw
