#include "io/killed_runs.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>

namespace bumpwave {

long pid_in_name(const std::string& name, const std::string& prefix, const std::string& suffix) {
  if (!name.starts_with(prefix) || !name.ends_with(suffix) ||
      name.size() <= prefix.size() + suffix.size())
    return -1;
  const std::string pid = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (pid.size() > 18 || pid.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(pid);
}

bool process_gone(long pid) {
  return pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace bumpwave
