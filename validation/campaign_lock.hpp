// An exclusive lock on a campaign tier folder (flock on "<tier>/.campaign.lock"):
// processes sharing a tier (`fbvv validate --case ID` in several shells) decide
// whether every case is complete, and run and write the analysis, one at a time, so
// the last one to finish a case always sees all of them and runs the analysis. Under
// `mpirun` only rank 0 takes it, after every rank has finished its runs (validation/
// run_queue.hpp), so the ranks never wait on it for each other, and an independent
// process sharing the tier meets rank 0 at the lock as it would any other process.
#pragma once
#include <filesystem>

namespace fbvv::validation {

class CampaignLock {
 public:
  /// Blocks until the lock is held; InputError if the lock file cannot be opened.
  explicit CampaignLock(const std::filesystem::path& tier_folder);
  ~CampaignLock();
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace fbvv::validation
