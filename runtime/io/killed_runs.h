#pragma once
// What a run killed outright leaves behind is named for its process (NAME.tmpPID,
// DIR.staging-PID, ...): the one test, for every writer here, of whether such a leftover is
// stale and may be finished or removed.
#include <string>

namespace bumpwave {

// The PID in NAME = PREFIX + digits + SUFFIX, or -1 when NAME is not of that form.
long pid_in_name(const std::string& name, const std::string& prefix,
                 const std::string& suffix = "");
// Whether the process `pid` has ended (never this one): what it left is stale.
bool process_gone(long pid);

}  // namespace bumpwave
