// The serial run queue and rank 0's dispatcher bookkeeping (run_queue.hpp).
#include "validation/run_queue.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "common/error.hpp"

namespace fbvv::validation {

std::optional<std::size_t> SerialRunQueue::next(std::size_t count) {
  if (next_ >= count) return std::nullopt;
  return next_++;
}

RunDispatcher::RunDispatcher(int ranks) : finished_(static_cast<std::size_t>(ranks), false) {
  if (ranks < 1) throw InputError(fmt::format("run dispatcher: {} ranks (need at least 1)", ranks));
}

std::optional<std::size_t> RunDispatcher::next(int rank, std::size_t count) {
  if (rank < 0 || static_cast<std::size_t>(rank) >= finished_.size())
    throw InputError(fmt::format("run dispatcher: rank {} of {}", rank, finished_.size()));
  if (count_ && *count_ != count && error_.empty())
    error_ = fmt::format(
        "rank {} sees {} runs in the tier where an earlier rank saw {}: every rank must be "
        "given the same campaign, tier and --case arguments",
        rank, count, *count_);
  if (!error_.empty()) stopped_ = true;
  count_ = count;
  if (stopped_ || next_ >= count || finished_[static_cast<std::size_t>(rank)]) {
    finished_[static_cast<std::size_t>(rank)] = true;
    return std::nullopt;
  }
  owners_.push_back(rank);
  return next_++;
}

void RunDispatcher::failed(int rank) {
  if (rank >= 0 && static_cast<std::size_t>(rank) < finished_.size())
    finished_[static_cast<std::size_t>(rank)] = true;
  stopped_ = true;
}

bool RunDispatcher::all_finished() const {
  return std::all_of(finished_.begin(), finished_.end(), [](bool f) { return f; });
}

bool RunDispatcher::others_finished() const {
  return std::all_of(finished_.begin() + 1, finished_.end(), [](bool f) { return f; });
}

}  // namespace fbvv::validation
