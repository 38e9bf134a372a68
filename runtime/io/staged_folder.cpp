#include "io/staged_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <string>
#include <system_error>

#include "io/killed_runs.h"

namespace bumpwave {
namespace {

namespace fs = std::filesystem;

fs::path beside(const fs::path& directory, const std::string& what, long pid) {
  return directory.string() + "." + what + "-" + std::to_string(pid);
}

// A run killed outright left its staging folder (removed), or, between the two renames of the
// fallback swap, the earlier folder set aside (put back when DIR is missing, else removed).
void clear_leftovers(const fs::path& directory) {
  std::error_code error;
  const fs::path parent = directory.parent_path().empty() ? "." : directory.parent_path();
  const std::string name = directory.filename().string();
  for (const auto& e : fs::directory_iterator(parent, error)) {
    const std::string entry = e.path().filename().string();
    if (process_gone(pid_in_name(entry, name + ".staging-"))) {
      fs::remove_all(e.path(), error);
    } else if (process_gone(pid_in_name(entry, name + ".old-"))) {
      if (!fs::exists(directory))
        fs::rename(e.path(), directory, error);
      else
        fs::remove_all(e.path(), error);
    }
  }
}

}  // namespace

StagedFolder::StagedFolder(fs::path directory) : directory_(std::move(directory)) {
  clear_leftovers(directory_);
  staging_ = beside(directory_, "staging", ::getpid());
  fs::remove_all(staging_);
  fs::create_directories(staging_);
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code error;
  fs::remove_all(staging_, error);
}

void StagedFolder::commit() {
  if (!fs::exists(directory_)) {
    fs::rename(staging_, directory_);
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, directory_.c_str(),
                         RENAME_EXCHANGE) == 0) {
    fs::remove_all(staging_);  // now the earlier folder
  } else {
    // A file system without the atomic exchange: the earlier folder set aside, then replaced.
    const fs::path old = beside(directory_, "old", ::getpid());
    fs::remove_all(old);
    fs::rename(directory_, old);
    fs::rename(staging_, directory_);
    fs::remove_all(old);
  }
  committed_ = true;
}

}  // namespace bumpwave
