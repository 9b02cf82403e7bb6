// `sawtooth bench --scale` (app/tools/bench_scale.h) at two small sizes: the cell widens with N, every rate
// and memory figure is a measured number, and the lattice rows have collided by the timed steps.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace saw {
namespace {

namespace fs = std::filesystem;

TEST(BenchScale, WidensTheCellWithNAndMeasuresEverySize) {
  const fs::path out = fs::temp_directory_path() / ("sawtooth_bench_scale_" + std::to_string(getpid()) + ".json");
  const std::string cmd = std::string("'") + SAWTOOTH_BINARY + "' bench --scale --sizes 500,2500 --steps 20 --json >'" +
                          out.string() + "' 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(out);
  const nlohmann::json j = nlohmann::json::parse(text.str());
  ASSERT_EQ(j["rows"].size(), 2u);
  // 10 teeth (43 cm) per 2000 beads: 500 beads in 10 teeth, 2500 in 20.
  EXPECT_EQ(j["rows"][0]["teeth"].get<double>(), 10);
  EXPECT_EQ(j["rows"][1]["teeth"].get<double>(), 20);
  EXPECT_NEAR(j["rows"][1]["length_m"].get<double>(), 20 * 0.043, 1e-9);
  for (const auto& r : j["rows"]) {
    EXPECT_GT(r["ns_per_particle_step"].get<double>(), 0);
    EXPECT_GE(r["bytes_per_bead"].get<double>(), 0);
    // The lattice rows, 0.1 d apart, close their gap in sqrt(2 x 0.6 mm / g) = 11 ms of free fall, so by
    // the end of the 20 ms warm-up and the timed steps beads have collided: some overlap was recorded.
    EXPECT_GT(r["max_overlap_percent_d"].get<double>(), 0);
  }
}

}  // namespace
}  // namespace saw
