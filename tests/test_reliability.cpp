// What survives what: byte-identical outputs, kill-and-resume, interrupts,
// foreign checkpoints, bad output locations, damaged inputs. Each test drives
// the real command line (BEDLOAD_EXE) in a scratch directory.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_scratch.hpp"
#include "core/atomic_file.hpp"
#include "core/isa.hpp"
#include "h5_read.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kExe = BEDLOAD_EXE;

using bedload::test::exit_code;
using bedload::test::slurp;

// a scratch directory of this file's tests
struct Scratch : bedload::test::Scratch {
  explicit Scratch(const std::string& name) : bedload::test::Scratch("reliability", name) {}
};

// Runs bedload with args; kill_after_ms >= 0 sends sig after that long. Returns the wait status.
int run_cli(const std::vector<std::string>& args, int kill_after_ms = -1, int sig = SIGKILL,
            const std::vector<std::string>& env = {}) {
  return bedload::test::run_program(kExe, args, kill_after_ms, sig, env);
}

// The file's bytes with the wall-clock datasets (/provenance/timing/*) zeroed.
std::string masked_bytes(const std::string& path) {
  std::string bytes = slurp(path);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << path;
  int masked = 0;
  for (const char* name :
       {"started_utc", "finished_utc", "wall_s", "ns_per_particle_step", "resumed_from_step"}) {
    const hid_t d = H5Dopen2(f, (std::string("/provenance/timing/") + name).c_str(), H5P_DEFAULT);
    EXPECT_GE(d, 0) << name;
    const haddr_t at = H5Dget_offset(d);
    const hsize_t size = H5Dget_storage_size(d);
    EXPECT_NE(at, HADDR_UNDEF) << name << ": not contiguous";
    if (at != HADDR_UNDEF && at + size <= bytes.size()) {
      std::fill(bytes.begin() + at, bytes.begin() + at + size, '\0');
      ++masked;
    }
    H5Dclose(d);
  }
  H5Fclose(f);
  EXPECT_EQ(masked, 5);
  return bytes;
}

// A summary without its wall-clock fields (output_h5 names the file).
json untimed_summary(const std::string& path) {
  json j = json::parse(slurp(path));
  for (const char* k : {"wall_s", "ns_per_particle_step", "output_h5"}) j.erase(k);
  for (const char* k : {"wall_s", "started_utc", "finished_utc", "resumed_from_step"})
    j["provenance"].erase(k);
  return j;
}

// A scene with every cache in play: moving pebbles, feedback, near lists,
// snapshots; long enough to be killed at several points.
void write_scene(const std::string& path, double duration, bool adaptive = false,
                 const std::string& feedback = "momentum_balance") {
  std::ofstream(path) << json{{"sediment.sigma", 1.0},     {"flow.shields", 0.06},
                              {"flow.feedback", feedback}, {"time.duration", duration},
                              {"time.transient", 0.2},     {"time.dt", 2e-5},
                              {"output.window", 0.05},     {"output.snapshot_interval", 0.25},
                              {"time.adaptive", adaptive}, {"output.progress", false}}
                             .dump();
}

// The step a run's last life resumed from (provenance.resumed_from_step; -1: it started afresh).
long long resumed_from(const Scratch& s, const std::string& name) {
  return json::parse(slurp(s / (name + ".summary.json")))["provenance"]["resumed_from_step"];
}

void expect_same_run(const Scratch& s, const std::string& a, const std::string& b) {
  EXPECT_EQ(untimed_summary(s / (a + ".summary.json")), untimed_summary(s / (b + ".summary.json")));
  EXPECT_TRUE(masked_bytes(s / (a + ".h5")) == masked_bytes(s / (b + ".h5")))
      << a << ".h5 and " << b << ".h5 differ outside /provenance/timing";
  EXPECT_EQ(slurp(s / (a + ".series.dat")).substr(200), slurp(s / (b + ".series.dat")).substr(200));
  EXPECT_FALSE(fs::exists(s / (b + ".h5.checkpoint"))) << "a finished run leaves no checkpoint";
}

}  // namespace

// A whole-file write to a path that is a pipe (as /dev/null is a device) writes into it and
// leaves it what it was: renaming a temporary file over it would replace it with a file.
TEST(Output, AWholeFileWriteToAPipeLeavesThePipe) {
  bedload::test::Scratch dir("reliability", "pipe");
  const std::string fifo = dir / "out.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // the reading end first (non-blocking), so that the write neither waits nor, should the pipe
  // be replaced, leaves a reader waiting: the few bytes fit in the pipe's buffer
  const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  bedload::write_file_atomic(fifo, "{\"a\": 1}\n");
  char buf[64];
  const ssize_t n = ::read(fd, buf, sizeof buf);
  ::close(fd);
  EXPECT_EQ(std::string(buf, n > 0 ? static_cast<size_t>(n) : 0), "{\"a\": 1}\n");
  struct stat st;
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the pipe was replaced by a file";
}

TEST(Output, SameManifestAndSeedGiveTheSameBytesOutsideTheTimingDatasets) {
  Scratch s("bytes");
  const std::string m = std::string(BEDLOAD_SOURCE_DIR) + "/tests/cases/tiny_run.json";
  ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / "a.h5", "--quiet"})), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // another second on the clock
  ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / "b.h5", "--quiet"})), 0);
  const std::string a = slurp(s / "a.h5"), b = slurp(s / "b.h5");
  ASSERT_EQ(a.size(), b.size());
  EXPECT_NE(a, b) << "the timing datasets should differ (different start times)";
  EXPECT_TRUE(masked_bytes(s / "a.h5") == masked_bytes(s / "b.h5"))
      << "bytes differ outside /provenance/timing";
  EXPECT_EQ(untimed_summary(s / "a.summary.json"), untimed_summary(s / "b.summary.json"));
}

TEST(Resume, KillsHalfwayThroughCheckpointWritesResumeBitForBit) {
  Scratch s("ckpt-kill");
  const std::string m = s / "m.json";
  write_scene(m, 1.0);
  ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / "ref.h5", "--checkpoint-every", "0.1"})), 0);
  for (int k : {1, 4, 9}) {
    const std::string name = "k" + std::to_string(k);
    const std::vector<std::string> args = {
        "run", m, "--out", s / (name + ".h5"), "--checkpoint-every", "0.1", "--resume"};
    const int st = run_cli(args, -1, 0, {"BEDLOAD_FAULT_KILL_IN_CHECKPOINT=" + std::to_string(k)});
    ASSERT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL)
        << "checkpoint " << k << ": status " << st;
    EXPECT_TRUE(fs::exists(s / (name + ".h5.checkpoint.tmp"))) << "killed inside the write";
    EXPECT_FALSE(fs::exists(s / (name + ".h5"))) << "no final file from a killed run";
    // the second life is killed in its own first checkpoint write, the third finishes
    ASSERT_TRUE(WIFSIGNALED(run_cli(args, -1, 0, {"BEDLOAD_FAULT_KILL_IN_CHECKPOINT=1"})));
    ASSERT_EQ(exit_code(run_cli(args)), 0) << "checkpoint " << k;
    // a resume that quietly restarted from step 0 would give the same bits: it must have resumed
    // (killed inside the first checkpoint, twice, the run has none whole and starts afresh)
    if (k == 1)
      EXPECT_EQ(resumed_from(s, name), -1) << "resumed from a half-written checkpoint";
    else
      EXPECT_GT(resumed_from(s, name), 0) << "checkpoint " << k << ": the last life did not resume";
    expect_same_run(s, "ref", name);
  }
}

TEST(Resume, TheTwoRegionRuleResumesBitForBitToo) {
  Scratch s("ckpt-two-region");
  const std::string m = s / "m.json";
  write_scene(m, 0.8, false, "two_region");
  ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / "ref.h5", "--checkpoint-every", "0.1"})), 0);
  const std::vector<std::string> args = {
      "run", m, "--out", s / "a.h5", "--checkpoint-every", "0.1", "--resume"};
  ASSERT_TRUE(WIFSIGNALED(run_cli(args, -1, 0, {"BEDLOAD_FAULT_KILL_IN_CHECKPOINT=4"})));
  ASSERT_EQ(exit_code(run_cli(args)), 0);
  EXPECT_GT(resumed_from(s, "a"), 0) << "the second life did not resume";
  expect_same_run(s, "ref", "a");
}

TEST(Resume, AdaptiveRunKilledInACheckpointResumesBitForBit) {
  Scratch s("ckpt-adaptive");
  const std::string m = s / "m.json";
  write_scene(m, 1.5, true);
  ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / "ref.h5", "--checkpoint-every", "0.05"})), 0);
  const std::vector<std::string> args = {
      "run", m, "--out", s / "a.h5", "--checkpoint-every", "0.05", "--resume"};
  ASSERT_TRUE(WIFSIGNALED(run_cli(args, -1, 0, {"BEDLOAD_FAULT_KILL_IN_CHECKPOINT=12"})));
  ASSERT_EQ(exit_code(run_cli(args)), 0);
  EXPECT_GT(resumed_from(s, "a"), 0) << "the second life did not resume";
  expect_same_run(s, "ref", "a");
}

TEST(Resume, SigkillAtRandomTimesThenResumeIsBitForBit) {
  Scratch s("sigkill");
  const std::string m = s / "m.json";
  write_scene(m, 3.0);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / "ref.h5", "--checkpoint-every", "0.1"})), 0);
  const int wall_ms = static_cast<int>(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  std::mt19937 rng(std::random_device{}());
  const std::vector<std::string> args = {
      "run", m, "--out", s / "a.h5", "--checkpoint-every", "0.1", "--resume"};
  int kills = 0;
  for (int life = 0; life < 6; ++life) {  // kill each life at a random moment of its first 60 %
    const int at = std::uniform_int_distribution<int>(20, std::max(40, wall_ms * 6 / 10))(rng);
    const int st = run_cli(args, at, SIGKILL);
    std::printf("life %d: SIGKILL after %d ms of ~%d ms: %s\n", life, at, wall_ms,
                WIFSIGNALED(st) ? "killed" : "finished first");
    if (!WIFSIGNALED(st)) break;
    ++kills;
  }
  if (!fs::exists(s / "a.summary.json")) {
    ASSERT_EQ(exit_code(run_cli(args)), 0);
  }
  EXPECT_GE(kills, 1);
  expect_same_run(s, "ref", "a");
}

TEST(Resume, SigintWritesACheckpointAndPartialNamesOnly) {
  Scratch s("sigint");
  const std::string m = s / "m.json";
  write_scene(m, 3.0);
  ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / "ref.h5", "--checkpoint-every", "0"})), 0);
  const std::vector<std::string> args = {
      "run", m, "--out", s / "a.h5", "--checkpoint-every", "0", "--resume"};
  const int st = run_cli(args, 150, SIGINT);
  ASSERT_EQ(exit_code(st), 4) << "SIGINT: checkpoint, partial results, exit 4";
  EXPECT_TRUE(fs::exists(s / "a.partial.h5"));
  EXPECT_TRUE(fs::exists(s / "a.partial.summary.json"));
  EXPECT_EQ(json::parse(slurp(s / "a.partial.summary.json"))["status"], "interrupted");
  EXPECT_FALSE(fs::exists(s / "a.h5")) << "an interrupted run must not take the final name";
  EXPECT_FALSE(fs::exists(s / "a.summary.json"));
  EXPECT_TRUE(fs::exists(s / "a.h5.checkpoint"));
  ASSERT_EQ(exit_code(run_cli(args, 100, SIGTERM)), 4) << "SIGTERM does the same";
  ASSERT_EQ(exit_code(run_cli(args)), 0);
  EXPECT_GT(resumed_from(s, "a"), 0) << "the run after SIGTERM did not resume";
  EXPECT_FALSE(fs::exists(s / "a.partial.h5")) << "the finished run removes the partial results";
  expect_same_run(s, "ref", "a");
}

// make counts a run done when its summary exists: a kill between two outputs
// must leave no summary, and the next run (make's rerun, --resume) writes them all
TEST(Resume, ARunKilledBetweenItsOutputsHasNoSummaryAndIsRedone) {
  Scratch s("outputs");
  const std::string m = s / "m.json";
  write_scene(m, 0.6);
  ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / "ref.h5", "--checkpoint-every", "0.1"})), 0);
  for (const std::string stage : {"h5", "xmf", "series"}) {
    const std::string name = "after_" + stage;
    const std::vector<std::string> args = {
        "run", m, "--out", s / (name + ".h5"), "--checkpoint-every", "0.1", "--resume"};
    const int st = run_cli(args, -1, 0, {"BEDLOAD_FAULT_KILL_AFTER=" + stage});
    ASSERT_TRUE(WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL) << stage << ": status " << st;
    EXPECT_TRUE(fs::exists(s / (name + ".h5"))) << "killed after the " << stage << " output";
    EXPECT_FALSE(fs::exists(s / (name + ".summary.json")))
        << "killed after " << stage << ": a summary says done";
    EXPECT_TRUE(fs::exists(s / (name + ".h5.checkpoint")))
        << "the checkpoint outlives a kill before the summary";
    ASSERT_EQ(exit_code(run_cli(args)), 0) << stage;
    EXPECT_GT(resumed_from(s, name), 0) << stage << ": the rerun did not resume";
    EXPECT_TRUE(fs::exists(s / (name + ".series.dat")) &&
                fs::exists(s / (name + ".profiles.dat")) && fs::exists(s / (name + ".xmf")));
    expect_same_run(s, "ref", name);
  }
}

TEST(Resume, ACheckpointOfAnotherManifestIsSetAsideNotUsed) {
  Scratch s("foreign");
  const std::string m = s / "m.json";
  write_scene(m, 0.6);
  ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / "ref.h5", "--set", "seed=2"})), 0);
  const std::vector<std::string> a = {"run", m,         "--out", s / "a.h5", "--checkpoint-every",
                                      "0.1", "--resume"};
  ASSERT_TRUE(WIFSIGNALED(
      run_cli(a, -1, 0, {"BEDLOAD_FAULT_KILL_IN_CHECKPOINT=3"})));  // seed 1's checkpoint
  std::vector<std::string> b = a;
  b.insert(b.end(), {"--set", "seed=2"});
  ASSERT_EQ(exit_code(run_cli(b)), 0);
  EXPECT_TRUE(fs::exists(s / "a.h5.checkpoint.stale"));
  EXPECT_EQ(resumed_from(s, "a"), -1) << "another manifest's checkpoint was used";
  expect_same_run(s, "ref", "a");
  // a damaged checkpoint (flipped byte) is set aside too
  ASSERT_TRUE(WIFSIGNALED(run_cli(a, -1, 0, {"BEDLOAD_FAULT_KILL_IN_CHECKPOINT=3"})));
  fs::remove(s / "a.h5.checkpoint.prev");
  {
    std::fstream f(s / "a.h5.checkpoint", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(1000);
    f.put('\x55');
  }
  ASSERT_EQ(exit_code(run_cli(b)), 0);
  expect_same_run(s, "ref", "a");
}

TEST(BadEnvironment, UnwritableOutputFailsBeforeTheFirstStep) {
  Scratch s("unwritable");
  const std::string m = s / "m.json";
  write_scene(m, 1e5);  // a day of simulation: the test times out if it starts
  for (const std::string& out :
       std::vector<std::string>{"/nonexistent/dir/x.h5", "/proc/bedload-x.h5", s / "m.json/x.h5"}) {
    const std::string cmd = kExe + " run " + m + " --out " + out + " --quiet 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    std::string msg;
    char buf[512];
    while (fgets(buf, sizeof buf, p)) msg += buf;
    const int st = pclose(p);
    EXPECT_EQ(exit_code(st), 1) << out << ": " << msg;
    EXPECT_NE(msg.find("cannot write " + out), std::string::npos) << msg;
  }
}

TEST(BadEnvironment, FullDiskGivesAMessageAndNoFileUnderTheFinalName) {
  Scratch s("full");
  const std::string m = s / "m.json";
  write_scene(m, 0.6);
  // a 64 kB file-size limit: every write beyond it fails as on a full disk
  const std::string cmd =
      "ulimit -f 64 && " + kExe + " run " + m + " --out " + (s / "a.h5") + " --quiet 2>&1";
  FILE* p = popen(("sh -c '" + cmd + "'").c_str(), "r");
  std::string msg;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) msg += buf;
  const int st = pclose(p);
  EXPECT_NE(exit_code(st), 0) << msg;
  EXPECT_NE(msg.find("bedload: error: "), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(s / "a.h5")) << msg;
  EXPECT_FALSE(fs::exists(s / "a.summary.json"));
  for (const auto& e : fs::directory_iterator(s.dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
}

TEST(BadEnvironment, TruncatedAndForeignFilesAreNamedNotRead) {
  Scratch s("inputs");
  const std::string m = std::string(BEDLOAD_SOURCE_DIR) + "/tests/cases/tiny_run.json";
  ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / "a.h5", "--quiet"})), 0);
  const std::string bytes = slurp(s / "a.h5");
  std::ofstream(s / "trunc.h5", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  auto output_of = [](const std::string& cmd, int& code) {
    FILE* p = popen((cmd + " 2>&1").c_str(), "r");
    std::string msg;
    char buf[512];
    while (fgets(buf, sizeof buf, p)) msg += buf;
    code = exit_code(pclose(p));
    return msg;
  };
  int code = 0;
  std::string msg = output_of(kExe + " summary " + (s / "trunc.h5"), code);
  EXPECT_NE(code, 0);
  EXPECT_NE(msg.find("truncated or damaged"), std::string::npos) << msg;
  msg = output_of(kExe + " frame " + m, code);
  EXPECT_NE(code, 0);
  EXPECT_NE(msg.find("not an HDF5 file"), std::string::npos) << msg;
  msg = output_of(kExe + " frame " + (s / "a.h5") + " --frame 1000", code);
  EXPECT_NE(code, 0);
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
  msg = output_of(std::string(BEDLOAD_FIT_EXE) + " " + (s / "a.h5"), code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(msg.find("an HDF5 file, not a run summary"), std::string::npos) << msg;
  const std::string sum = slurp(s / "a.summary.json");
  std::ofstream(s / "cut.summary.json") << sum.substr(0, sum.size() / 3);
  msg = output_of(std::string(BEDLOAD_FIT_EXE) + " " + (s / "cut.summary.json"), code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(msg.find("not valid JSON"), std::string::npos) << msg;
  msg = output_of(kExe + " run " + (s / "missing.json"), code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(msg.find("missing.json"), std::string::npos) << msg;
}

namespace {
std::vector<hsize_t> numbers(const std::string& s) {
  std::vector<hsize_t> v;
  std::istringstream in(s);
  for (hsize_t x; in >> x;) v.push_back(x);
  return v;
}
}  // namespace

TEST(Output, XdmfPointsOnlyAtDatasetsThatExistWithTheShapesItStates) {
  Scratch s("xdmf");
  const std::string m = std::string(BEDLOAD_SOURCE_DIR) + "/tests/cases/tiny_run.json";
  ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / "a.h5", "--quiet", "--set",
                               "output.snapshot_interval=0.02"})),
            0);
  const std::string x = slurp(s / "a.xmf");
  ASSERT_FALSE(x.empty()) << "no a.xmf beside a.h5";
  EXPECT_NE(x.find("<Xdmf Version=\"2.0\""), std::string::npos);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen((s / "a.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  // every HDF item: <DataItem Dimensions="D" ... Format="HDF">FILE:PATH</DataItem>
  const std::regex hdf(
      R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*Format="HDF">([^:<]+):([^<]+)</DataItem>)re");
  int items = 0;
  for (auto it = std::sregex_iterator(x.begin(), x.end(), hdf); it != std::sregex_iterator();
       ++it, ++items) {
    const std::string file = (*it)[2], path = (*it)[3];
    EXPECT_EQ(file, "a.h5") << "points at another file";
    EXPECT_EQ(bedload::test::dims_of(f, path), numbers((*it)[1]))
        << path << ": missing, or not of the stated shape";
  }
  // every hyperslab selects inside its dataset: start + count <= dims
  const std::regex slab(R"re(Format="XML">([0-9 ]+)</DataItem>\s*)re"
                        R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*Format="HDF">)re");
  int slabs = 0;
  for (auto it = std::sregex_iterator(x.begin(), x.end(), slab); it != std::sregex_iterator();
       ++it, ++slabs) {
    const auto sel = numbers((*it)[1]), dims = numbers((*it)[2]);
    ASSERT_EQ(sel.size(), 9u);
    ASSERT_EQ(dims.size(), 3u);
    for (int d = 0; d < 3; ++d)
      EXPECT_LE(sel[d] + sel[3 + d] * (sel[6 + d] - 1), dims[d] - 1) << "dimension " << d;
  }
  // one grid per snapshot, at the snapshot's time
  std::vector<hsize_t> frames = bedload::test::dims_of(f, "/particles/pebbles/position/time");
  ASSERT_EQ(frames.size(), 1u);
  std::vector<double> t(frames[0]);
  const hid_t ts = H5Dopen2(f, "/particles/pebbles/position/time", H5P_DEFAULT);
  H5Dread(ts, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data());
  H5Dclose(ts);
  H5Fclose(f);
  const std::regex time_re(R"re(<Time Value="([^"]+)"/>)re");
  std::vector<double> xt;
  for (auto it = std::sregex_iterator(x.begin(), x.end(), time_re); it != std::sregex_iterator();
       ++it)
    xt.push_back(std::stod((*it)[1]));
  ASSERT_EQ(xt.size(), t.size());
  EXPECT_GE(t.size(), 3u);
  for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(xt[k], t[k], 1e-9);
  EXPECT_EQ(slabs, static_cast<int>(3 * t.size()))
      << "position, velocity, angular velocity per frame";
  EXPECT_EQ(items, static_cast<int>(4 * t.size()) + 2)
      << "three slabs and the radius per frame, bedrock position and radius";
}

namespace {
// A kernel this build has (CMake's BEDLOAD_BUILT_KERNELS) and this CPU runs
bool kernel_here(const std::string& k) {
  return (" " + std::string(BEDLOAD_BUILT_KERNELS) + " ").find(" " + k + " ") !=
             std::string::npos &&
         bedload::cpu_runs(k.c_str());
}
}  // namespace

// One binary, a kernel per instruction set (engine/cli/kernel_dispatch.hpp): every kernel this CPU
// runs gives the bits of the baseline one, under both feedbacks of the flow
TEST(Kernels, EveryKernelGivesTheSameBits) {
  Scratch s("kernels");
  const std::string m = s / "m.json";
  std::ofstream(m) << json{{"sediment.count", 50},    {"box.length_x", 0.4},
                           {"box.width_y", 0.4},      {"time.dt", 1e-5},
                           {"time.duration", 0.3},    {"time.transient", 0.1},
                           {"output.progress", false}}
                          .dump();
  auto without_kernel = [&](const std::string& name) {
    json j = untimed_summary(s / (name + ".summary.json"));
    EXPECT_TRUE(j["provenance"].contains("isa"));
    j["provenance"].erase("isa");
    return j;
  };
  // the kernels this build has (CMake) that this CPU runs: each must run and agree
  const std::string built = BEDLOAD_BUILT_KERNELS;
  int compared = 0, expected_runs = 0;
  for (const std::string feedback : {"momentum_balance", "two_region"}) {
    const std::string base = "baseline_" + feedback;
    ASSERT_EQ(exit_code(run_cli({"run", m, "--out", s / (base + ".h5"), "--quiet", "--set",
                                 "flow.feedback=" + feedback},
                                -1, 0, {"BEDLOAD_KERNEL=baseline"})),
              0);
    EXPECT_EQ(json::parse(slurp(s / (base + ".summary.json")))["provenance"]["isa"], "baseline");
    for (const std::string kernel : {"avx2", "avx512"}) {
      const std::string name = kernel + "_" + feedback;
      const int st = run_cli(
          {"run", m, "--out", s / (name + ".h5"), "--quiet", "--set", "flow.feedback=" + feedback},
          -1, 0, {"BEDLOAD_KERNEL=" + kernel});
      if (!kernel_here(kernel)) {
        // refused with a message and exit code 1, never a crash
        EXPECT_EQ(exit_code(st), 1) << kernel << ": not in this build or CPU, yet not refused";
        std::printf("kernel %s: not run here (this CPU or build lacks it)\n", kernel.c_str());
        continue;
      }
      ASSERT_EQ(exit_code(st), 0) << kernel << ", " << feedback << ": the kernel's run failed";
      EXPECT_EQ(json::parse(slurp(s / (name + ".summary.json")))["provenance"]["isa"], kernel);
      EXPECT_EQ(without_kernel(name), without_kernel(base)) << kernel << ", " << feedback;
      EXPECT_EQ(slurp(s / (name + ".series.dat")), slurp(s / (base + ".series.dat")))
          << kernel << ", " << feedback;
      EXPECT_EQ(slurp(s / (name + ".profiles.dat")), slurp(s / (base + ".profiles.dat")))
          << kernel << ", " << feedback;
      ++compared;
    }
  }
  for (const char* k : {"avx2", "avx512"}) expected_runs += kernel_here(k) ? 2 : 0;
  std::printf("%d kernel runs compared with the baseline\n", compared);
  EXPECT_EQ(compared, expected_runs) << "kernels built: '" << built << "'";
  // a kernel that is not one is refused with its name
  EXPECT_EQ(exit_code(run_cli({"--version"}, -1, 0, {"BEDLOAD_KERNEL=sse9"})), 1);
}

// The reference scenes under every kernel give the stored fingerprints
// (reference_data/physics_fingerprints.txt): the physics stamp names what each
// kernel does, not only the portable build
TEST(Kernels, EveryKernelGivesTheStoredFingerprints) {
  const std::string stored =
      slurp(std::string(BEDLOAD_SOURCE_DIR) + "/reference_data/physics_fingerprints.txt");
  int compared = 0;
  for (const std::string kernel : {"baseline", "avx2", "avx512"}) {
    if (kernel != "baseline" && !kernel_here(kernel)) continue;
    const std::string cmd = "BEDLOAD_KERNEL=" + kernel + " " + kExe + " fingerprints";
    FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::string out;
    char buf[256];
    while (fgets(buf, sizeof buf, p)) out += buf;
    ASSERT_EQ(pclose(p), 0) << kernel;
    EXPECT_EQ(out, stored) << kernel << ": the reference scenes give other fingerprints";
    ++compared;
  }
  EXPECT_GE(compared, 1);
  std::printf("%d kernels gave the stored fingerprints\n", compared);
}
