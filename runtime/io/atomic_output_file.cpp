#include "io/atomic_output_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "io/interruption.h"
#include "io/killed_runs.h"

namespace bumpwave {
namespace {

namespace fs = std::filesystem;

// Whether the file name is PREFIX followed by the PID of a process that is gone.
bool left_by_a_killed_run(const std::string& name, const std::string& prefix,
                          const std::string& suffix = "") {
  return process_gone(pid_in_name(name, prefix, suffix));
}

std::string journal_of(const std::string& target, long pid) {
  return target + ".commit" + std::to_string(pid);
}

// A journal's renames: "temporary<TAB>target" lines.
std::vector<std::pair<std::string, std::string>> read_journal(const fs::path& journal) {
  std::vector<std::pair<std::string, std::string>> renames;
  std::ifstream in(journal);
  for (std::string line; std::getline(in, line);)
    if (const auto tab = line.find('\t'); tab != std::string::npos)
      renames.emplace_back(line.substr(0, tab), line.substr(tab + 1));
  return renames;
}

// A run killed between commit_together's renames left a journal beside each of its targets:
// the first later run to write any of them makes the remaining renames (their temporaries are
// complete: every file was finished before the journal was written), so the set is whole
// again, then removes the copies. Then TARGET.tmpPID files of runs killed outright go.
void finish_or_remove_stale(const std::string& target) {
  std::error_code error;
  const fs::path path(target);
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const std::string name = path.filename().string();
  std::vector<fs::path> entries;
  for (const auto& entry : fs::directory_iterator(folder, error)) entries.push_back(entry.path());
  for (const fs::path& entry : entries) {
    const std::string file = entry.filename().string();
    if (left_by_a_killed_run(file, name + ".commit")) {
      const long pid = std::stol(file.substr(name.size() + 7));
      const auto renames = read_journal(entry);
      for (const auto& [temporary, into] : renames)
        if (fs::exists(temporary, error)) fs::rename(temporary, into, error);
      for (const auto& [temporary, into] : renames) fs::remove(journal_of(into, pid), error);
      fs::remove(entry, error);
    } else if (left_by_a_killed_run(file, name + ".tmp") ||
               left_by_a_killed_run(file, name + ".commit", ".part")) {
      fs::remove(entry, error);
    }
  }
}

// Writes the journal of the renames beside every target (each copy whole: written as .part,
// then renamed). Throws, having removed what it wrote, if one cannot be written.
void write_journals(const std::vector<std::pair<std::string, std::string>>& renames) {
  std::vector<std::string> written;
  auto undo = [&] {
    for (const std::string& j : written) std::remove(j.c_str());
  };
  for (const auto& [temporary, target] : renames) {
    const std::string journal = journal_of(target, ::getpid()), part = journal + ".part";
    {
      std::ofstream out(part);
      for (const auto& [t, into] : renames) out << t << '\t' << into << '\n';
      out.close();
      if (!out || std::rename(part.c_str(), journal.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(part.c_str());
        undo();
        throw std::runtime_error(target + ": cannot write its commit journal: " + reason);
      }
    }
    written.push_back(journal);
  }
}

}  // namespace

void commit_together(const std::vector<AtomicOutputFile*>& files) {
  for (AtomicOutputFile* f : files) f->finish();
  sigset_t held, previous;
  sigemptyset(&held);
  sigaddset(&held, SIGINT);
  sigaddset(&held, SIGTERM);
  ::sigprocmask(SIG_BLOCK, &held, &previous);
  std::vector<std::pair<std::string, std::string>> renames;
  // Absolute, for a next run started elsewhere.
  for (AtomicOutputFile* f : files)
    renames.emplace_back(fs::absolute(f->temporary()).string(), fs::absolute(f->path()).string());
  try {
    // Against SIGKILL, which cannot be held: the next run completes the renames.
    if (files.size() > 1) write_journals(renames);
    for (AtomicOutputFile* f : files) f->publish();
  } catch (...) {
    ::sigprocmask(SIG_SETMASK, &previous, nullptr);
    throw;
  }
  if (files.size() > 1)
    for (const auto& [temporary, target] : renames) {
      const std::string journal = journal_of(target, ::getpid());
      std::remove(journal.c_str());
    }
  ::sigprocmask(SIG_SETMASK, &previous, nullptr);
}

AtomicOutputFile::AtomicOutputFile(std::string path)
    : path_(std::move(path)), temporary_(path_ + ".tmp" + std::to_string(::getpid())) {
  finish_or_remove_stale(path_);
  slot_ = register_temporary(temporary_);
  stream_.open(temporary_);
  if (!stream_) throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
}

AtomicOutputFile::~AtomicOutputFile() {
  release_temporary(slot_);
  if (committed_) return;
  stream_.close();
  std::remove(temporary_.c_str());
}

void AtomicOutputFile::commit() {
  finish();
  publish();
}

void AtomicOutputFile::finish() {
  stream_.close();
  if (!stream_)
    throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno) +
                             " (a full disk or a lost folder)");
}

void AtomicOutputFile::publish() {
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error(
        path_ + ": cannot rename the finished file into place: " + std::strerror(errno));
  release_temporary(slot_);
  committed_ = true;
}

}  // namespace bumpwave
