#include "atomic_output_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace bumpwave {
namespace {

// The temporaries being written, for the signal handler: fixed storage, as a handler may not
// allocate. SIGINT and SIGTERM remove them, then end the process as the signal would, or, when
// the program has a handler of its own (soilfe unwinds to clean its staging folder), leave the
// rest to it.
constexpr int max_open = 16;
char open_temporaries[max_open][4096];
volatile std::sig_atomic_t in_use[max_open];
struct sigaction previous_int, previous_term;

extern "C" void remove_temporaries_and_exit(int signal) {
  for (int i = 0; i < max_open; ++i)
    if (in_use[i]) ::unlink(open_temporaries[i]);
  const struct sigaction& previous = signal == SIGINT ? previous_int : previous_term;
  if (!(previous.sa_flags & SA_SIGINFO) && previous.sa_handler != SIG_DFL &&
      previous.sa_handler != SIG_IGN) {
    previous.sa_handler(signal);
    return;
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

int register_temporary(const std::string& path) {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_exit;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, &previous_int);
    ::sigaction(SIGTERM, &action, &previous_term);
    return true;
  }();
  (void)installed;
  for (int i = 0; i < max_open; ++i)
    if (!in_use[i] && path.size() < sizeof open_temporaries[i]) {
      std::strcpy(open_temporaries[i], path.c_str());
      in_use[i] = 1;
      return i;
    }
  return -1;  // not removed on a signal; the next run's sweep removes it
}

// TARGET.tmpPID files of runs that were killed outright (their PID is gone).
void remove_stale_temporaries(const std::string& target) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path path(target);
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const std::string prefix = path.filename().string() + ".tmp";
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const long owner = std::stol(pid);
    if (owner != ::getpid() && ::kill(static_cast<pid_t>(owner), 0) != 0 && errno == ESRCH)
      fs::remove(entry.path(), error);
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
  try {
    for (AtomicOutputFile* f : files) f->publish();
  } catch (...) {
    ::sigprocmask(SIG_SETMASK, &previous, nullptr);
    throw;
  }
  ::sigprocmask(SIG_SETMASK, &previous, nullptr);
}

AtomicOutputFile::AtomicOutputFile(std::string path)
    : path_(std::move(path)), temporary_(path_ + ".tmp" + std::to_string(::getpid())) {
  remove_stale_temporaries(path_);
  slot_ = register_temporary(temporary_);
  stream_.open(temporary_);
  if (!stream_) throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
}

AtomicOutputFile::~AtomicOutputFile() {
  if (slot_ >= 0) in_use[slot_] = 0;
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
  if (slot_ >= 0) in_use[slot_] = 0;
  committed_ = true;
}

}  // namespace bumpwave
