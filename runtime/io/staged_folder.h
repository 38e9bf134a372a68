#pragma once
// A folder that appears whole or not at all: written as DIR.staging-PID beside DIR, then
// swapped in for DIR by commit() and the earlier DIR removed. Destroyed uncommitted (a failure,
// or the unwinding after SIGINT or SIGTERM, io/interruption.h) it is removed, and DIR stays as
// it was. Unlike OutputStaging, which merges a run's files into a folder that may hold its
// inputs, the new folder replaces the old one: nothing of an earlier run remains among the new
// outputs. The leftovers of a run killed outright (DIR.staging-PID, DIR.old-PID) are cleared by
// the next one on DIR.
#include <filesystem>

namespace bumpwave {

class StagedFolder {
 public:
  explicit StagedFolder(std::filesystem::path directory);
  ~StagedFolder();  // removes the staging folder unless committed
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::filesystem::path& path() const { return staging_; }  // write here
  void commit();

 private:
  std::filesystem::path directory_, staging_;
  bool committed_ = false;
};

}  // namespace bumpwave
