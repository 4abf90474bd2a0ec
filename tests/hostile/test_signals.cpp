// Hostile-input suite: signals. SIGINT and SIGTERM sent to a real fbvv child while it
// runs (`run --snapshots`, `validate`, `bench`) stop the run's writing, then remove the
// program's staging folders, say so, and end the process by the signal (exit status 130/143 in a
// shell); the staging folder of a SIGKILLed run is recognised (reserved name, marker) and removed
// by a later run or by `fbvv report`, and nothing else of that name is touched.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <sstream>
#include <thread>

#include "tests/hostile/hostile_cli.hpp"

namespace fbvv::hostile {
namespace {

namespace fs = std::filesystem;

const std::string kExe = FBVV_EXE;

bool has_text(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
bool no_paths(const std::vector<std::string>& paths) {
  return paths.empty();
}

/// The pair case made long (1 s of simulated time, a row every 10 time steps: 1e5 rows,
/// within the row limit of a series), so a run with snapshots writes thousands of VTK files
/// for as long as the test needs; the pair starts at rest, so it stays in the box.
std::string long_case(bool snapshots) {
  std::string text = kPairCase;
  text.replace(text.find("end_time = 1e-4"), 15, "end_time = 1\noutput_interval = 1e-5");
  text.replace(text.find("velocity = [0.25, 0, 0]"), 23, "velocity = [0.0, 0, 0]");
  text.replace(text.find("velocity = [-0.25, 0, 0]"), 24, "velocity = [0.0, 0, 0]");
  if (snapshots) text += "[output]\nsnapshots = true\n";
  return text;
}

/// An fbvv child with stdout/stderr in files of the scratch folder.
struct Child {
  pid_t pid = -1;
  fs::path err_file;
  int status = 0;

  Child(const std::vector<std::string>& argv, const fs::path& cwd) : err_file(cwd / ".child-err") {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Child() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
  }
  void signal_and_wait(int sig) {
    ::kill(pid, sig);
    ::waitpid(pid, &status, 0);
    pid = -1;
  }
  std::string err() const { return read_file(err_file); }
};

/// Waits (up to 60 s) until `ready` holds; false on timeout.
bool wait_until(const std::function<bool()>& ready) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// Files below root (recursively) whose name ends with suffix.
std::size_t files_ending_with(const fs::path& root, const std::string& suffix) {
  std::size_t n = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    n += name.size() >= suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  }
  return n;
}

/// Paths below root that an interrupted write could leave: staging folders (the
/// current and the former naming) and generated case files set aside.
std::vector<std::string> staging_left_below(const fs::path& root) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".fbvv-staging-", 0) == 0 || name.find(".tmp") != std::string::npos ||
        (name[0] == '.' && name.find(".toml.") != std::string::npos))
      found.push_back(fs::relative(e.path(), root).string());
  }
  return found;
}

void expect_ended_by(const Child& c, int sig, const char* name) {
  ASSERT_TRUE(WIFSIGNALED(c.status)) << "status " << c.status << "; stderr: " << c.err();
  EXPECT_EQ(WTERMSIG(c.status), sig);
  EXPECT_PRED2(has_text, c.err(), std::string("interrupted by ") + name);
}

void interrupt_run_with_snapshots(int sig, const char* name) {
  ScratchDir tmp;
  write_file(tmp.path() / "long.toml", long_case(false));
  Child c({kExe, "run", "long.toml", "-q", "--snapshots", "-o", "out/long"}, tmp.path());
  ASSERT_GT(c.pid, 0);
  ASSERT_TRUE(wait_until([&] { return files_ending_with(tmp.path() / "out", ".vtk") > 200; }));
  c.signal_and_wait(sig);
  expect_ended_by(c, sig, name);
  // The run stopped writing first, then its staging folder went: counted, none left.
  EXPECT_PRED2(has_text, c.err(), "removed 1 staging folder(s)");
  EXPECT_FALSE(has_text(c.err(), "could not remove")) << c.err();
  EXPECT_PRED1(no_paths, staging_left_below(tmp.path()));
  EXPECT_EQ(files_ending_with(tmp.path(), ".vtk"), 0u);
  EXPECT_FALSE(fs::exists(tmp.path() / "out" / "long"));
}

TEST(Signals, SigintDuringRunWithSnapshotsRemovesTheStagedSnapshots) {
  interrupt_run_with_snapshots(SIGINT, "SIGINT");
}

TEST(Signals, SigtermDuringRunWithSnapshotsRemovesTheStagedSnapshots) {
  interrupt_run_with_snapshots(SIGTERM, "SIGTERM");
}

TEST(Signals, SigtermDuringValidateRemovesItsStaging) {
  ScratchDir tmp;
  // A campaign folder of its own, under the name of a campaign whose analysis is
  // registered: its one case is the long pair case with snapshots.
  const fs::path def = tmp.path() / "campaigns" / "kuwagi2000";
  fs::create_directories(def);
  write_file(def / "base.toml", long_case(true));
  write_file(def / "campaign.toml", R"(name = "kuwagi2000"
title = "a long case to interrupt"
base_case = "base.toml"
[[case]]
id = "a"
title = "A"
[[tier]]
id = "t"
description = "one long case"
)");
  Child c({kExe, "validate", "kuwagi2000", "--campaigns", "campaigns", "--tier", "t", "-q", "-o",
           "out"},
          tmp.path());
  ASSERT_GT(c.pid, 0);
  ASSERT_TRUE(wait_until([&] { return files_ending_with(tmp.path() / "out", ".vtk") > 200; }));
  c.signal_and_wait(SIGTERM);
  expect_ended_by(c, SIGTERM, "SIGTERM");
  EXPECT_PRED1(no_paths, staging_left_below(tmp.path() / "out"));
  EXPECT_EQ(files_ending_with(tmp.path() / "out", ".vtk"), 0u);
  EXPECT_FALSE(fs::exists(tmp.path() / "out" / "kuwagi2000" / "t" / "a"));
  EXPECT_TRUE(fs::exists(tmp.path() / "out" / "kuwagi2000" / "t" / "a.toml"));
}

TEST(Signals, SigintDuringBenchEndsByTheSignalWithNoResult) {
  ScratchDir tmp;
  Child c({kExe, "bench", "--case", "settled-2d", "--threads", "1", "--steps", "100000000", "-o",
           "out"},
          tmp.path());
  ASSERT_GT(c.pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  c.signal_and_wait(SIGINT);
  expect_ended_by(c, SIGINT, "SIGINT");
  EXPECT_FALSE(fs::exists(tmp.path() / "out" / "settled-2d"));
  if (fs::exists(tmp.path() / "out")) {
    EXPECT_PRED1(no_paths, staging_left_below(tmp.path() / "out"));
  }
}

/// Starts `run --snapshots -o <out>` and SIGKILLs it once it has staged snapshots;
/// returns the staging folder it left.
fs::path killed_run(const fs::path& cwd, const std::string& out) {
  Child c({kExe, "run", "long.toml", "-q", "--snapshots", "-o", out}, cwd);
  const fs::path staging = (cwd / out).parent_path() / (".fbvv-staging-" + std::to_string(c.pid));
  EXPECT_TRUE(wait_until([&] { return files_ending_with(staging, ".vtk") > 50; }))
      << "no staging folder " << staging;
  c.signal_and_wait(SIGKILL);
  return staging;
}

/// A folder with the reserved name of a live process (this test): never stale.
fs::path live_staging_folder(const fs::path& parent) {
  const fs::path folder = parent / (".fbvv-staging-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::string stat = read_file("/proc/self/stat");
  std::istringstream fields(stat.substr(stat.rfind(')') + 1));
  std::string field, start;
  for (int k = 3; k <= 22 && (fields >> field); ++k) start = field;
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  write_file(folder / ".fbvv-staging",
             "{\"fbvv_staging\": 1, \"pid\": " + std::to_string(::getpid()) + ", \"host\": \"" +
                 host + "\", \"start_time\": \"" + start + "\"}\n");
  return folder;
}

TEST(Signals, StagingOfAKilledRunIsRemovedByTheNextRunBesideIt) {
  ScratchDir tmp;
  write_file(tmp.path() / "long.toml", long_case(false));
  write_file(tmp.path() / "case.toml", kPairCase);
  const fs::path stale = killed_run(tmp.path(), "out/long");
  ASSERT_TRUE(fs::exists(stale / ".fbvv-staging"));
  // Not a staging folder: the reserved name without a marker, and one of a live process.
  fs::create_directories(tmp.path() / "out" / ".fbvv-staging-1");
  write_file(tmp.path() / "out" / ".fbvv-staging-1" / "mine.txt", "mine\n");
  const fs::path live = live_staging_folder(tmp.path() / "out");
  const auto r = run_cli({kExe, "run", "case.toml", "-q", "-o", "out/pair"}, tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_EQ(read_file(tmp.path() / "out" / ".fbvv-staging-1" / "mine.txt"), "mine\n");
  EXPECT_TRUE(fs::exists(live / ".fbvv-staging"));
}

TEST(Signals, StagingOfAKilledRunIsSkippedAndRemovedByTheReport) {
  ScratchDir tmp;
  write_file(tmp.path() / "long.toml", long_case(false));
  write_file(tmp.path() / "case.toml", kPairCase);
  ASSERT_EQ(
      run_cli({kExe, "run", "case.toml", "-q", "-o", "results/run/pair"}, tmp.path()).exit_code, 0);
  const fs::path stale = killed_run(tmp.path(), "results/run/long");
  ASSERT_TRUE(fs::exists(stale / ".fbvv-staging"));
  const auto r = run_cli({kExe, "report", "-i", "results", "-o", "report"}, tmp.path());
  ASSERT_NE(r.exit_code, 2) << r.err;
  EXPECT_PRED2(has_text, r.err, "removed the staging folder of a killed fbvv process");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(tmp.path() / "results" / "run" / "pair" / "metrics.json"));
}

}  // namespace
}  // namespace fbvv::hostile
