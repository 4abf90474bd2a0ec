// The MPI work queue of `mpirun fbvv validate` (mpi_run_queue.hpp): rank 0 dispatches
// run indexes by point-to-point messages from a helper thread; every wait sleep-polls.
#include "app/mpi_run_queue.hpp"

#include <fmt/core.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "app/rank_stderr.hpp"
#include "common/error.hpp"

namespace fbvv::app {
namespace {

// Message tags: a rank's request (payload {kind, number of runs}), rank 0's answer
// (the run index, or -1: none left), and rank 0's release at its end.
constexpr int tag_request = 7101;
constexpr int tag_answer = 7102;
constexpr int tag_release = 7103;
constexpr long long request_next = 0;
constexpr long long request_failed = 1;

/// Waits for `request` to complete, sleeping between tests (from 1 ms up to `longest`):
/// Open MPI's MPI_Wait would spin a core at 100 %.
void sleep_wait(MPI_Request& request, std::chrono::milliseconds longest) {
  auto pause = std::chrono::milliseconds(1);
  int done = 0;
  while (true) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, longest);
  }
}

class MpiRunQueue final : public validation::RunQueue {
 public:
  MpiRunQueue() {
    int provided = 0;
    // Rank 0's helper thread makes the MPI calls while its main thread runs a case;
    // the main thread calls MPI again only after joining it: serialised use.
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    if (provided < MPI_THREAD_SERIALIZED && size_ > 1) {
      fmt::print(stderr,
                 "fbvv: error: this MPI library gives no MPI_THREAD_SERIALIZED support, which "
                 "rank 0's dispatcher thread needs\n");
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    if (size_ > 1) stderr_ = std::make_unique<RankPrefixedStderr>(log_prefix());
    if (rank_ == 0) {
      dispatcher_ = std::make_unique<validation::RunDispatcher>(size_);
      if (size_ > 1) helper_ = std::thread([this] { serve(); });
    }
  }

  ~MpiRunQueue() override {
    if (rank_ == 0) {
      {
        const std::lock_guard<std::mutex> hold(mutex_);
        if (!dispatcher_->finished(0)) dispatcher_->failed(0);  // hand out nothing more
      }
      if (helper_.joinable()) helper_.join();
      long long code = 0;
      for (int r = 1; r < size_; ++r)
        MPI_Send(&code, 1, MPI_LONG_LONG, r, tag_release, MPI_COMM_WORLD);
    } else {
      if (!finished_) {
        long long failed[2] = {request_failed, 0};
        MPI_Send(failed, 2, MPI_LONG_LONG, 0, tag_request, MPI_COMM_WORLD);
      }
      // Rank 0 may analyse for a while: MPI_Finalize would wait for it spinning.
      long long code = 0;
      MPI_Request release;
      MPI_Irecv(&code, 1, MPI_LONG_LONG, 0, tag_release, MPI_COMM_WORLD, &release);
      sleep_wait(release, std::chrono::milliseconds(100));
    }
    MPI_Finalize();
  }

  MpiRunQueue(const MpiRunQueue&) = delete;
  MpiRunQueue& operator=(const MpiRunQueue&) = delete;

  std::optional<std::size_t> next(std::size_t count) override {
    if (finished_) return std::nullopt;
    std::optional<std::size_t> index;
    if (rank_ == 0) {
      const std::lock_guard<std::mutex> hold(mutex_);
      index = dispatcher_->next(0, count);
    } else {
      long long request[2] = {request_next, static_cast<long long>(count)};
      MPI_Send(request, 2, MPI_LONG_LONG, 0, tag_request, MPI_COMM_WORLD);
      long long answer = -1;
      MPI_Request pending;
      MPI_Irecv(&answer, 1, MPI_LONG_LONG, 0, tag_answer, MPI_COMM_WORLD, &pending);
      sleep_wait(pending, std::chrono::milliseconds(20));
      if (answer >= 0) index = static_cast<std::size_t>(answer);
    }
    finished_ = !index.has_value();
    return index;
  }

  bool wait_for_all() override {
    if (rank_ != 0) return false;            // rank 0 analyses; this rank waits for it at its end
    if (helper_.joinable()) helper_.join();  // returns once every other rank finished
    const std::lock_guard<std::mutex> hold(mutex_);
    if (!dispatcher_->error().empty()) throw InputError(dispatcher_->error());
    return true;
  }

  std::string log_prefix() const override {
    return size_ > 1 ? fmt::format("[rank {}/{}] ", rank_, size_) : std::string();
  }

 private:
  /// Rank 0's helper thread: answers the other ranks until each has finished.
  void serve() {
    auto pause = std::chrono::milliseconds(1);
    while (true) {
      {
        const std::lock_guard<std::mutex> hold(mutex_);
        if (dispatcher_->others_finished()) return;
      }
      int arrived = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, tag_request, MPI_COMM_WORLD, &arrived, &status);
      if (!arrived) {
        std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, std::chrono::milliseconds(20));
        continue;
      }
      pause = std::chrono::milliseconds(1);
      const int from = status.MPI_SOURCE;
      long long request[2] = {0, 0};
      MPI_Recv(request, 2, MPI_LONG_LONG, from, tag_request, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (request[0] == request_failed) {
        const std::lock_guard<std::mutex> hold(mutex_);
        dispatcher_->failed(from);
        continue;
      }
      std::optional<std::size_t> index;
      {
        const std::lock_guard<std::mutex> hold(mutex_);
        index = dispatcher_->next(from, static_cast<std::size_t>(request[1]));
      }
      long long answer = index ? static_cast<long long>(*index) : -1;
      MPI_Send(&answer, 1, MPI_LONG_LONG, from, tag_answer, MPI_COMM_WORLD);
    }
  }

  int rank_ = 0, size_ = 1;
  bool finished_ = false;  ///< this rank was told that no run is left
  std::mutex mutex_;       ///< guards dispatcher_ (rank 0: main and helper thread)
  std::unique_ptr<validation::RunDispatcher> dispatcher_;
  std::thread helper_;
  /// Every stderr line of this rank prefixed (N > 1); ends after MPI_Finalize.
  std::unique_ptr<RankPrefixedStderr> stderr_;
};

}  // namespace

bool launched_by_mpi_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

std::unique_ptr<validation::RunQueue> make_mpi_run_queue_if_launched() {
  if (!launched_by_mpi_launcher()) return nullptr;
  return std::make_unique<MpiRunQueue>();
}

}  // namespace fbvv::app
