// Interrupts (SIGINT, SIGTERM, SIGHUP) end every command cleanly: the staging folders
// and files this process created (results/atomic_dir.hpp: snapshots being written,
// results and generated case files not yet renamed into place) are removed once the
// command has stopped writing (the run loop observes the interrupt), a line
// on stderr says so, and the process then ends by the same signal, so the shell
// reports 128 + the signal number (130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP).
// A second signal while the cleanup runs ends the process at once.
#pragma once

namespace fbvv::app {

/// Installs the handlers and starts the thread that does the cleanup. Call once, at
/// the start of main, before any other thread exists.
void install_interrupt_cleanup();

/// If a signal arrived, never returns: tells the cleanup thread that the main thread
/// (the one that writes into staging) has stopped writing, and waits for it to end the
/// process (the Interrupted exception or a failure the interrupt caused in the main
/// thread is not reported as its own). Every exit path of a command calls it.
void wait_if_interrupted();

}  // namespace fbvv::app
