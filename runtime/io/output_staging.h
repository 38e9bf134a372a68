#pragma once
// A run's outputs committed as a whole. Everything is written into a staging folder inside
// the output folder (DIR/.soilfe-staging-PID); commit() marks it complete, then moves its
// entries into DIR (a snapshots/ folder replaces the old one whole; a load case's folder is
// merged, as it may hold that case's load file). A run that fails,
// is interrupted or runs out of disk leaves the earlier outputs as they were, and its staging
// folder is removed. If a run is killed outright, the next soilfe on DIR finishes what it
// left: a staging folder marked complete is moved in (the new set), an unmarked one removed
// (the old set stays), stray temporaries are deleted. On SIGINT or SIGTERM the program unwinds
// (io/interruption.h), and the staging folder goes with it.
#include <filesystem>
#include <string>

namespace bumpwave {

class OutputStaging {
 public:
  // Recovers DIR from earlier runs, then makes the staging folder.
  explicit OutputStaging(const std::filesystem::path& directory);
  ~OutputStaging();  // removes the staging folder unless committed
  OutputStaging(const OutputStaging&) = delete;
  OutputStaging& operator=(const OutputStaging&) = delete;

  const std::filesystem::path& path() const { return staging_; }  // write here
  void commit();

 private:
  std::filesystem::path directory_, staging_;
  bool committed_ = false;
};

// Brings DIR to a complete set after a killed run (see above); exposed for tests.
void recover_outputs(const std::filesystem::path& directory);

}  // namespace bumpwave
