// Outputs that cannot be written, for real and on demand. A run into a full disk (a 300 kB tmpfs,
// where the test may mount one) and into a read-only folder, and a run with each kind of output file
// made to fail through the writers' injection point (SAWTOOTH_FAIL_WRITE, render/write_faults.h): each
// exits with code 4 and a message naming the file and the cause, leaves no temporary file, keeps every
// output that was complete (each one reads back whole) and, where the disk lets it, records the
// failure in run.json.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/run/json_file.h"
#include "app/run/particle_csv.h"
#include "render/movie_concat.h"
#include "render/png_io.h"
#include "render/series_table.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sawtooth_test_writefail_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

struct Outcome {
  int code = -1;
  std::string output;  // stdout and stderr
};

// The binary with env (NAME=VALUE ...) in front; the test paths have no spaces.
Outcome runBinary(const fs::path& logDir, const std::string& args, const std::string& env = "") {
  const fs::path log = logDir / "log.txt";
  const std::string cmd = env + (env.empty() ? "" : " ") + SAWTOOTH_BINARY + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  o.output = text.str();
  return o;
}

// 20 beads, 1 ms of settling and 4 ms of shaking at dt = 1e-5 s (a fraction of a second): every kind of
// output — series, particle snapshots and PNGs, a movie of 5 frames, the plots, the checkpoint,
// trajectory frames in both formats.
void writeScene(const fs::path& file) {
  std::ofstream(file) << "name: writefail\ninclude: " << SAWTOOTH_SOURCE_DIR << "/scenes/defaults.yaml\n"
                      << "container: {teeth: 2, height: 8 cm}\n"
                         "gates: {left: {open_time: never}, right: {open_time: never}}\n"
                         "species: [{name: steel, count: 10}, {name: plastic, count: 10}]\n"
                         "solver: {integrator: verlet, dt: 1e-5 s, stiffness_cap: 2e7 Pa, duration: 0.004 s, "
                         "settle_time: 0.001 s}\n"
                         "output: {render: true, movie: true, fps: 1000, slow_motion: 25, width: 96, height: 64, sample_interval: 0.5 ms,"
                         " snapshots: [0, 0.002 s, end], trajectory: {every: 1 ms, formats: [vtk, lammps_dump]}}\n";
}

std::vector<std::string> filesUnder(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.is_regular_file()) names.push_back(fs::relative(e.path(), dir).string());
  return names;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Every file in the folder is whole: no temporary file or lock is left, and each output reads back.
void expectOnlyCompleteFiles(const fs::path& dir) {
  for (const std::string& name : filesUnder(dir)) {
    SCOPED_TRACE(name);
    EXPECT_FALSE(endsWith(name, ".tmp")) << "a temporary file is left";
    EXPECT_NE(name, "run.lock") << "the lock is released";
    const std::string path = (dir / name).string();
    if (endsWith(name, ".png")) {
      EXPECT_NO_THROW(readPng(path));
    }
    if (endsWith(name, ".mp4")) {
      EXPECT_GT(probeMovie(path).frames, 0);
    }
    if (name.rfind("particles_", 0) == 0) {
      EXPECT_NO_THROW(readParticleCsv(path));
    }
    if (name == "series.csv") {
      EXPECT_NO_THROW(readSeriesCsv(path));
    }
    if (name == "run.json") {
      EXPECT_FALSE(readJsonFileOrNull(path).is_null()) << "run.json parses";
    }
  }
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A tmpfs mounted at dir for the test's lifetime, where the test may mount one (root with
// CAP_SYS_ADMIN); mounted() is false elsewhere.
class TmpfsMount {
 public:
  TmpfsMount(const fs::path& dir, const std::string& options) : dir_(dir) {
    ok_ = mount("tmpfs", dir.c_str(), "tmpfs", options == "ro" ? MS_RDONLY : 0,
                options == "ro" ? "size=64k" : options.c_str()) == 0;
  }
  ~TmpfsMount() {
    if (ok_) umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return ok_; }

 private:
  fs::path dir_;
  bool ok_ = false;
};

TEST(WriteFailures, FullDiskStopsTheRunWithExitFourAndKeepsWhatWasComplete) {
  const fs::path d = tempDir("full");
  writeScene(d / "scene.yaml");
  const fs::path disk = d / "disk";
  fs::create_directories(disk);
  TmpfsMount tmpfs(disk, "size=300k");
  if (!tmpfs.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root with CAP_SYS_ADMIN)";
  const fs::path out = disk / "run";
  // Twice the snapshots and trajectory frames, larger pictures: some 600 kB, so the disk fills while
  // the run is writing them, not at its end.
  const std::string more = " --set 'output.snapshots=every 0.5 ms' --set output.trajectory.every=0.5ms"
                           " --set output.width=320 --set output.height=240";
  const Outcome o =
      runBinary(d, "run " + (d / "scene.yaml").string() + " --out " + out.string() + more + " --quiet");
  EXPECT_EQ(o.code, 4) << o.output;
  EXPECT_TRUE(contains(o.output, "cannot write " + out.string() + "/")) << o.output;
  EXPECT_TRUE(contains(o.output, "No space left on device (ENOSPC)")) << o.output;
  EXPECT_FALSE(contains(o.output, "terminate called")) << o.output;
  expectOnlyCompleteFiles(out);
  // The lock's reserve made room for the report.
  const nlohmann::json report = readJsonFileOrNull((out / "run.json").string());
  ASSERT_FALSE(report.is_null()) << o.output;
  EXPECT_EQ(jsonString(report, {"status"}), "write_failed");
  EXPECT_TRUE(contains(jsonString(report, {"write_error"}), "ENOSPC")) << jsonString(report, {"write_error"});
  EXPECT_EQ(jsonNumber(report, {"exit_code"}), 4);
}

TEST(WriteFailures, ReadOnlyFolderExitsFourNamingTheCause) {
  const fs::path d = tempDir("readonly");
  writeScene(d / "scene.yaml");
  const fs::path ro = d / "ro";
  fs::create_directories(ro);
  // A read-only file system where the test may mount one (root ignores permission bits), else a
  // folder without write permission (EACCES for anyone but root), else a folder that cannot exist.
  TmpfsMount tmpfs(ro, "ro");
  std::string cause = "(EROFS)";
  fs::path out = ro / "run";
  if (!tmpfs.mounted()) {
    if (geteuid() != 0) {
      fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
      cause = "(EACCES)";
    } else {
      out = "/proc/self/sawtooth-run";
      cause = "(ENOENT)";
    }
  }
  for (const fs::path& target : {out, ro}) {
    SCOPED_TRACE(target.string());
    if (target == ro && out.string().rfind("/proc", 0) == 0) continue;
    const Outcome o = runBinary(d, "run " + (d / "scene.yaml").string() + " --out " + target.string() + " --quiet");
    EXPECT_EQ(o.code, 4) << o.output;
    EXPECT_TRUE(contains(o.output, target.string())) << o.output;
    EXPECT_TRUE(contains(o.output, cause)) << o.output;
    EXPECT_FALSE(contains(o.output, "terminate called")) << o.output;
  }
  if (!tmpfs.mounted()) fs::permissions(ro, fs::perms::owner_all);
}

// One run per kind of output file, each made to fail: the run stops with exit 4 naming that file,
// the file is not there (neither whole nor as .tmp), and the other outputs are whole.
TEST(WriteFailures, EveryKindOfOutputFileFailsCleanly) {
  const fs::path d = tempDir("inject");
  writeScene(d / "scene.yaml");
  struct Kind {
    const char* pattern;  // SAWTOOTH_FAIL_WRITE
    const char* named;    // a file name the message names
  };
  const Kind kinds[] = {
      {"series.csv", "series.csv"},         {"particles_0.002.csv", "particles_0.002.csv"},
      {"particles_final.csv", "particles_final.csv"}, {"snapshot_0.002.png", "snapshot_0.002.png"},
      {"movie*.mp4", "movie.mp4"},          {"q.png", "q.png"},
      {"dx_cm.svg", "dx_cm.svg"},           {"run.json", "run.json"},
      {"checkpoint.bin", "checkpoint.bin"}, {"beads_000002.vtp", "beads_000002.vtp"},
      {"container.pvd", "container.pvd"},   {"dump.*.sawtooth", "dump."},
      {"sawtooth.pvsm", "sawtooth.pvsm"},
  };
  // Under the sanitizers (every run several times slower) one kind from each writer: the CSV stream,
  // the atomic text writer, the PNG writer, the movie encoder.
  const bool sanitizers = std::getenv("SAWTOOTH_SANITIZER_BUILD") != nullptr;
  for (const Kind& k : kinds) {
    const std::string pattern = k.pattern;
    if (sanitizers && pattern != "series.csv" && pattern != "run.json" && pattern != "snapshot_0.002.png" &&
        pattern != "movie*.mp4")
      continue;
    SCOPED_TRACE(k.pattern);
    const fs::path out = d / (std::string("out_") + std::to_string(&k - kinds));
    const Outcome o = runBinary(d, "run " + (d / "scene.yaml").string() + " --out " + out.string() + " --quiet",
                                std::string("SAWTOOTH_FAIL_WRITE='") + k.pattern + "'");
    EXPECT_EQ(o.code, 4) << o.output;
    EXPECT_TRUE(contains(o.output, k.named)) << o.output;
    EXPECT_TRUE(contains(o.output, "(ENOSPC)")) << o.output;
    EXPECT_FALSE(contains(o.output, "terminate called")) << o.output;
    expectOnlyCompleteFiles(out);
    for (const std::string& name : filesUnder(out))
      EXPECT_FALSE(fs::path(name).filename().string() == k.named) << "the failed file " << name << " is there";
    if (std::string(k.pattern) == "run.json") {
      EXPECT_FALSE(fs::exists(out / "run.json"));
      continue;
    }
    const nlohmann::json report = readJsonFileOrNull((out / "run.json").string());
    EXPECT_EQ(jsonString(report, {"status"}), "write_failed");
    EXPECT_TRUE(contains(jsonString(report, {"write_error"}), k.named)) << jsonString(report, {"write_error"});
    // The state at the stop is kept whenever its own file did not fail.
    if (std::string(k.pattern) != "particles_final.csv") {
      EXPECT_TRUE(fs::exists(out / "particles_final.csv"));
    }
  }
}

}  // namespace
}  // namespace saw
