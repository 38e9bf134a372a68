#include "processes.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include "io/interruption.h"

extern char** environ;

namespace bumpwave::driver {
namespace {

// A child started, its stdout copied from `pipe` when teed.
struct Child {
  pid_t pid = -1;
  int pipe = -1;
};

std::string name_of(const Command& c) {
  if (!c.name.empty()) return c.name;
  return std::filesystem::path(c.argv.at(0)).filename().string();
}

Child start(const Command& c) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  int copy[2] = {-1, -1};
  if (c.tee) {
    if (::pipe2(copy, O_CLOEXEC) != 0) throw std::runtime_error("cannot make a pipe");
    posix_spawn_file_actions_adddup2(&actions, copy[1], 1);
  } else if (!c.out.empty()) {
    const int mode = O_WRONLY | O_CREAT | (c.append ? O_APPEND : O_TRUNC);
    posix_spawn_file_actions_addopen(&actions, 1, c.out.c_str(), mode, 0644);
  }
  if (!c.err.empty())
    posix_spawn_file_actions_addopen(&actions, 2, c.err.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                     0644);
  std::vector<char*> argv;
  for (const std::string& a : c.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  Child child;
  const int error = ::posix_spawnp(&child.pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (copy[1] >= 0) ::close(copy[1]);
  if (error != 0) {
    if (copy[0] >= 0) ::close(copy[0]);
    throw std::runtime_error(fmt::format("cannot start {}: {}", c.argv[0], std::strerror(error)));
  }
  child.pipe = copy[0];
  return child;
}

int status_of(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// On SIGINT or SIGTERM: the signal passed on to every child, each waited for, then unwinding.
[[noreturn]] void forward_and_stop(const std::vector<pid_t>& children) {
  const int signal = interrupted();
  for (const pid_t pid : children) ::kill(pid, signal);
  for (const pid_t pid : children)
    while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  throw Interrupted(signal);
}

// Copies a teed child's stdout to its log and to ours until it closes.
void copy_output(const Command& c, const Child& child) {
  const int mode = O_WRONLY | O_CREAT | O_CLOEXEC | (c.append ? O_APPEND : O_TRUNC);
  const int log = ::open(c.out.c_str(), mode, 0644);
  char buffer[4096];
  for (;;) {
    if (interrupted()) {
      ::close(child.pipe);
      if (log >= 0) ::close(log);
      forward_and_stop({child.pid});
    }
    const ssize_t n = ::read(child.pipe, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (log >= 0 && ::write(log, buffer, n) != n) {
    }
    if (::write(1, buffer, n) != n) {
    }
  }
  ::close(child.pipe);
  if (log >= 0) ::close(log);
}

}  // namespace

Interrupted::Interrupted(int s)
    : std::runtime_error(fmt::format("interrupted by signal {}", s)), signal(s) {}

int run(const Command& command) {
  if (interrupted()) throw Interrupted(interrupted());
  const Child child = start(command);
  if (child.pipe >= 0) copy_output(command, child);
  int status = 0;
  while (::waitpid(child.pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
    if (interrupted()) forward_and_stop({child.pid});
  }
  if (interrupted()) throw Interrupted(interrupted());
  return status_of(status);
}

void run_or_fail(const Command& command) {
  const std::string& log = command.err.empty() ? command.out : command.err;
  if (const int status = run(command); status != 0)
    throw CommandFailed(fmt::format("{} failed (exit {}){}", name_of(command), status,
                                    log.empty() || log == "/dev/null" ? "" : " (see " + log + ")"));
}

std::vector<int> run_jobs(const std::vector<std::vector<Command>>& jobs, int parallel,
                          const std::function<void(std::size_t, int)>& on_end) {
  std::vector<int> status(jobs.size(), 0);
  std::vector<std::size_t> step(jobs.size(), 0);
  std::map<pid_t, std::size_t> running;  // child -> its job
  std::size_t next = 0;
  auto launch = [&](std::size_t job) {
    if (interrupted()) return;
    running[start(jobs[job][step[job]]).pid] = job;
  };
  for (;;) {
    while (running.size() < static_cast<std::size_t>(parallel) && next < jobs.size()) {
      if (!jobs[next].empty()) launch(next);
      ++next;
    }
    if (running.empty()) break;
    int raw = 0;
    const pid_t pid = ::waitpid(-1, &raw, 0);
    if (pid < 0 && errno != EINTR) throw std::runtime_error("waitpid failed");
    if (interrupted()) {
      if (pid > 0) running.erase(pid);
      std::vector<pid_t> children;
      for (const auto& [child, job] : running) children.push_back(child);
      forward_and_stop(children);
    }
    if (pid < 0 || !running.count(pid)) continue;
    const std::size_t job = running.at(pid);
    running.erase(pid);
    status[job] = status_of(raw);
    if (status[job] == 0 && ++step[job] < jobs[job].size())
      launch(job);
    else if (on_end)
      on_end(job, status[job]);
  }
  if (interrupted()) throw Interrupted(interrupted());
  return status;
}

int cores() {
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return CPU_COUNT(&set);
  return static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN));
}

int jobs_of(const std::string& text) {
  if (text.empty()) return cores();
  if (!std::regex_match(text, std::regex("[1-9][0-9]{0,5}")))
    throw std::invalid_argument("--jobs must be a whole number from 1, got '" + text + "'");
  return std::stoi(text);
}

std::string on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const std::string candidate = (folder.empty() ? "." : folder) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

}  // namespace bumpwave::driver
