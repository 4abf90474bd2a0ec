// The campaign tier lock (campaign_lock.hpp): flock(2), released when the process
// ends, however it ends.
#include "validation/campaign_lock.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/error.hpp"

namespace fbvv::validation {

CampaignLock::CampaignLock(const std::filesystem::path& tier_folder) {
  const auto file = tier_folder / ".campaign.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0)
    throw InputError(
        fmt::format("cannot open the campaign lock '{}': {}", file.string(), std::strerror(errno)));
  while (::flock(fd_, LOCK_EX) != 0)
    if (errno != EINTR) {
      const int err = errno;
      ::close(fd_);
      throw InputError(fmt::format("cannot lock '{}': {}", file.string(), std::strerror(err)));
    }
}

CampaignLock::~CampaignLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace fbvv::validation
