// Interrupt cleanup (interrupt_cleanup.hpp). The handler only writes the signal
// number into a pipe (async-signal-safe); a dedicated thread reads it, closes staging
// (results::begin_interrupt: no new staged path, no rename), waits until the main
// thread has stopped writing (it polls the interrupt, unwinds and parks in
// wait_if_interrupted), removes the staging folders under the lock that also orders
// renames out of them, and re-raises.
#include "app/interrupt_cleanup.hpp"
#include "app/rank_stderr.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <string>
#include <thread>

#include "results/atomic_dir.hpp"

namespace fbvv::app {
namespace {

int wake_pipe[2] = {-1, -1};
volatile sig_atomic_t interrupted = 0;

void on_signal(int sig) {
  if (interrupted) {  // a second signal: no more waiting for the cleanup
    ::signal(sig, SIG_DFL);
    ::raise(sig);
    return;
  }
  interrupted = sig;
  const unsigned char b = static_cast<unsigned char>(sig);
  const int saved = errno;
  [[maybe_unused]] const ssize_t n = ::write(wake_pipe[1], &b, 1);
  errno = saved;
}

/// How long the cleanup waits for the writing thread to stop before it removes the
/// staging folders anyway (each retried for staging_removal_time): the run loop polls
/// the interrupt every time step, so a command stops within a time step or one file.
constexpr auto writer_stop_limit = std::chrono::seconds(10);
constexpr auto staging_removal_time = std::chrono::seconds(2);

void clean_up_on_signal() {
  unsigned char b = 0;
  while (::read(wake_pipe[0], &b, 1) != 1)
    if (errno != EINTR) return;
  const int sig = b;
  // Writers first: no new staging, then the main thread observes the interrupt and
  // unwinds (wait_if_interrupted); only then is what it staged removed.
  results::begin_interrupt();
  bool writer_stopped = true;
  if (results::has_own_staging())
    writer_stopped = results::wait_for_staged_writer(writer_stop_limit);
  const auto removal = results::remove_own_staging(staging_removal_time);
  const char* name = sigabbrev_np(sig);
  std::string msg = fmt::format(
      "\nfbvv: interrupted by SIG{}: {}\n", name ? name : "?",
      removal.removed ? fmt::format("removed {} staging folder(s) of unfinished writes (results "
                                    "already complete are kept)",
                                    removal.removed)
                      : std::string("no staging folder to remove"));
  for (const auto& left : removal.left)
    msg += fmt::format("fbvv: could not remove the staging folder {}{}\n", left,
                       writer_stopped ? "" : " (the run did not stop in time)");
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, msg.data(), msg.size());
  stop_rank_prefixed_stderr();  // under mpirun: forwards this line before the end
  ::signal(sig, SIG_DFL);
  ::raise(sig);  // ends the process by the signal, as the caller expects
  ::_exit(128 + sig);
}

}  // namespace

void wait_if_interrupted() {
  if (!interrupted) return;
  results::staged_writer_stopped();  // the cleanup may now remove what was staged
  while (true) ::pause();
}

void install_interrupt_cleanup() {
  if (::pipe2(wake_pipe, O_CLOEXEC) != 0) return;  // then signals keep their default
  std::thread(clean_up_on_signal).detach();
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
}

}  // namespace fbvv::app
