#include "io/output_staging.h"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "io/killed_runs.h"

namespace bumpwave {
namespace {

namespace fs = std::filesystem;

const std::string staging_prefix = ".soilfe-staging-", trash_prefix = ".soilfe-trash-";
const std::string marker = ".complete";

// Moves one entry of a complete staging folder into DIR: files over the old ones; a snapshots
// folder in place of the old one (set aside first, then removed: no stale frames remain);
// other folders (one per load case) merged file by file, as they may hold the run's inputs.
void move_in(const fs::path& entry, const fs::path& directory) {
  const fs::path target = directory / entry.filename();
  if (!fs::is_directory(entry)) {
    fs::rename(entry, target);
  } else if (entry.filename() == "snapshots" && fs::exists(target)) {
    const fs::path trash = directory / (trash_prefix + std::to_string(::getpid()));
    fs::remove_all(trash);
    fs::rename(target, trash);
    fs::rename(entry, target);
    fs::remove_all(trash);
  } else if (!fs::exists(target)) {
    fs::rename(entry, target);
  } else {
    std::vector<fs::path> inner;
    for (const auto& e : fs::directory_iterator(entry)) inner.push_back(e.path());
    std::sort(inner.begin(), inner.end());
    for (const fs::path& e : inner) move_in(e, target);
    fs::remove(entry);
  }
}

void move_all_in(const fs::path& staging, const fs::path& directory) {
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(staging))
    if (e.path().filename() != marker) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  for (const fs::path& e : entries) move_in(e, directory);
  fs::remove_all(staging);
}

}  // namespace

void recover_outputs(const fs::path& directory) {
  std::error_code error;
  if (!fs::is_directory(directory, error)) return;
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(directory, error)) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  for (const fs::path& e : entries) {
    const std::string name = e.filename().string();
    if (process_gone(pid_in_name(name, staging_prefix))) {
      if (fs::exists(e / marker))
        move_all_in(e, directory);
      else
        fs::remove_all(e);
    } else if (process_gone(pid_in_name(name, trash_prefix))) {
      fs::remove_all(e);
    } else if (const auto at = name.rfind(".tmp"); at != std::string::npos && at > 0) {
      // NAME.tmpPID of the per-file writers, from a run killed while writing
      if (process_gone(pid_in_name(name, name.substr(0, at + 4)))) fs::remove(e, error);
    }
  }
}

OutputStaging::OutputStaging(const fs::path& directory) : directory_(directory) {
  recover_outputs(directory_);
  staging_ = directory_ / (staging_prefix + std::to_string(::getpid()));
  fs::remove_all(staging_);
  fs::create_directories(staging_);
}

OutputStaging::~OutputStaging() {
  if (committed_) return;
  std::error_code error;
  fs::remove_all(staging_, error);
}

void OutputStaging::commit() {
  // The marker first: from here on the new set is complete, and a kill mid-way is finished by
  // the next run instead of undone.
  std::ofstream(staging_ / marker) << "complete\n";
  if (!fs::exists(staging_ / marker))
    throw std::runtime_error(
        fmt::format("{}: cannot mark the outputs complete", staging_.string()));
  move_all_in(staging_, directory_);
  committed_ = true;
}

}  // namespace bumpwave
