// Atomic writes under an interrupt (results/atomic_dir.hpp): once begin_interrupt() has
// run nothing more is staged or renamed; the removal of the staging folders waits for
// the writing thread to stop (a writer made slow on purpose after it observes the
// interrupt, so the order is exercised deterministically), survives entries that
// appear and vanish while it runs (a writer that ignores the interrupt for a while),
// and leaves alone a registered folder whose marker does not name this process.
// begin_interrupt() cannot be undone, so every test runs in a forked child and reports
// its failed checks back through a file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "results/atomic_dir.hpp"
#include "sample_result.hpp"

namespace fbvv::results {
namespace {

using testing::ScratchDir;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

/// The failed checks of a child, one a line.
struct ChildChecks {
  std::string failed;
  void check(bool ok, const std::string& what) {
    if (!ok) failed += what + "\n";
  }
};

/// Runs body in a forked child; the checks it failed become failures of this test.
void in_child(const fs::path& scratch, const std::function<void(ChildChecks&)>& body) {
  const fs::path report = scratch / "child-failures.txt";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ChildChecks c;
    try {
      body(c);
    } catch (const std::exception& e) {
      c.failed += std::string("unexpected exception: ") + e.what() + "\n";
    }
    std::ofstream(report) << c.failed;
    ::_exit(c.failed.empty() ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  std::ifstream in(report);
  const std::string failed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "status " << status << "; failed in the child:\n"
      << failed;
}

/// Names in dir (not recursive).
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> n;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) n.push_back(e.path().filename().string());
  return n;
}

std::size_t files_below(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) ++n;
  return n;
}

/// One snapshot as the VTK writer writes it: a temporary name, then renamed. False if
/// the folder is gone (the write fails, as the real writer's would).
bool write_snapshot(const fs::path& dir, std::size_t k) {
  const fs::path file = dir / ("particles_" + std::to_string(k) + ".vtk");
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) return false;
    out << "# vtk DataFile Version 3.0\nsnapshot " << k << "\n";
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  return !ec;
}

template <class E, class F>
bool throws(F&& f) {
  try {
    f();
  } catch (const E&) {
    return true;
  } catch (...) {
  }
  return false;
}

TEST(AtomicInterrupt, AfterTheInterruptBeginsNothingIsStagedOrRenamed) {
  ScratchDir tmp;
  const fs::path out = tmp.path() / "out";
  in_child(tmp.path(), [&](ChildChecks& c) {
    const fs::path staged = staging_sibling(out / "result.json");
    write_file_durably(staged, "{}\n");
    c.check(!interrupt_requested(), "interrupt_requested before begin_interrupt");
    begin_interrupt();
    c.check(interrupt_requested(), "interrupt_requested after begin_interrupt");
    c.check(throws<Interrupted>([] { throw_if_interrupted(); }), "throw_if_interrupted");
    c.check(throws<Interrupted>([&] { replace_with_staged(staged, out / "result.json"); }),
            "replace_with_staged is refused");
    c.check(!fs::exists(out / "result.json"), "nothing renamed into place");
    c.check(throws<Interrupted>([&] { (void)staging_sibling(tmp.path() / "other" / "x"); }),
            "staging_sibling is refused");
    c.check(!fs::exists(tmp.path() / "other" / (".fbvv-staging-" + std::to_string(::getpid()))),
            "no new staging folder");
    c.check(throws<Interrupted>([&] { (void)make_staging_dir(out / "run", ".snapshots"); }),
            "make_staging_dir is refused");
    c.check(throws<Interrupted>([&] { write_file_atomically(out / "case.toml", "x"); }),
            "write_file_atomically is refused");
    c.check(!fs::exists(out / "case.toml"), "no file written");
    const StagingRemoval r = remove_own_staging();
    c.check(r.removed == 1 && r.left.empty(),
            "one staging folder removed, got " + std::to_string(r.removed));
    c.check(names_in(out).empty(), "the output folder is empty after the removal");
  });
}

TEST(AtomicInterrupt, RemovalWaitsForAWriterThatStopsLate) {
  ScratchDir tmp;
  const fs::path out = tmp.path() / "out";
  in_child(tmp.path(), [&](ChildChecks& c) {
    const fs::path stage = make_staging_dir(out / "run", ".snapshots");
    std::atomic<std::size_t> written{0};
    std::atomic<bool> last_written{false};
    // The run loop: writes snapshots until it observes the interrupt; then (the delay
    // a long time step or a large snapshot would take) writes one more, and stops.
    std::thread writer([&] {
      while (!interrupt_requested())
        if (write_snapshot(stage, written)) ++written;
      std::this_thread::sleep_for(300ms);
      last_written = write_snapshot(stage, 1000000);
      staged_writer_stopped();
    });
    while (written < 200) std::this_thread::sleep_for(1ms);
    const auto start = std::chrono::steady_clock::now();
    begin_interrupt();
    c.check(has_own_staging(), "has_own_staging while the writer runs");
    const bool stopped = wait_for_staged_writer(10s);
    const auto waited = std::chrono::steady_clock::now() - start;
    c.check(stopped, "the writer said it stopped");
    c.check(waited >= 300ms, "the wait lasted until the writer stopped");
    c.check(last_written, "the writer's last snapshot was written before the removal");
    const StagingRemoval r = remove_own_staging();
    writer.join();
    c.check(r.removed == 1 && r.left.empty(), "one staging folder removed");
    c.check(names_in(out).empty(),
            "nothing left beside the target (" + std::to_string(files_below(out)) + " entries)");
  });
}

TEST(AtomicInterrupt, RemovalOutlastsAWriterThatIgnoresTheInterruptForAWhile) {
  ScratchDir tmp;
  const fs::path out = tmp.path() / "out";
  in_child(tmp.path(), [&](ChildChecks& c) {
    const fs::path stage = make_staging_dir(out / "run", ".snapshots");
    for (std::size_t k = 0; k < 2000; ++k) write_snapshot(stage, k);
    // Two writers that go on creating and renaming files (each entry appears, and its
    // temporary name vanishes) during the removal, until 200 ms have passed or the
    // folder is gone under them.
    std::atomic<bool> go{false};
    const auto writer = [&](std::size_t first) {
      while (!go) std::this_thread::yield();
      const auto until = std::chrono::steady_clock::now() + 200ms;
      for (std::size_t k = first; std::chrono::steady_clock::now() < until; ++k)
        if (!write_snapshot(stage, k) && !fs::exists(stage)) break;
    };
    std::thread w1(writer, 10000), w2(writer, 20000000);
    begin_interrupt();
    go = true;
    const StagingRemoval r = remove_own_staging(5s);
    w1.join();
    w2.join();
    c.check(r.removed == 1, "the staging folder was removed");
    for (const auto& why : r.left) c.check(false, "left: " + why);
    c.check(names_in(out).empty(),
            "nothing left beside the target (" + std::to_string(files_below(out)) + " entries)");
  });
}

TEST(AtomicInterrupt, AFolderNotMarkedAsThisProcessIsLeftAlone) {
  ScratchDir tmp;
  const fs::path out = tmp.path() / "out";
  in_child(tmp.path(), [&](ChildChecks& c) {
    const fs::path staged = staging_sibling(out / "result.json");
    const fs::path folder = staged.parent_path();
    // Someone else's now: the marker names another process, and a file of theirs.
    std::ofstream(folder / staging_marker_name)
        << "{\"fbvv_staging\": 1, \"pid\": 1, \"host\": \"elsewhere\", \"start_time\": \"1\"}\n";
    std::ofstream(folder / "theirs.txt") << "theirs\n";
    begin_interrupt();
    const StagingRemoval r = remove_own_staging();
    c.check(r.removed == 0, "nothing counted as removed");
    c.check(r.left.size() == 1 && r.left[0].find("does not name this process") != std::string::npos,
            "the folder is reported as left alone");
    c.check(fs::exists(folder / "theirs.txt"), "their file is kept");
  });
}

}  // namespace
}  // namespace fbvv::results
