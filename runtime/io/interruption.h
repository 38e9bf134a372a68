#pragma once
// SIGINT and SIGTERM, handled in one place for every program. The temporaries being written
// (registered here by the atomic writers) are removed at once; then the process ends as the
// signal would, or, once catch_interruptions() was called (soilfe, which unwinds to remove its
// staging folder), the signal is recorded for the program to poll with interrupted().
#include <string>

namespace bumpwave {

void catch_interruptions();
int interrupted();  // the signal received after catch_interruptions(), or 0
// Throws std::runtime_error ("interrupted (signal N) during WHAT; ...") once one arrived: long
// loops call it, so that a run ends within a second of the signal whatever it is doing.
void stop_if_interrupted(const char* what);

// A temporary to remove on SIGINT or SIGTERM: its slot, or -1 when none is free (the next
// run's sweep removes it then). release_temporary(slot) once it is renamed or removed.
int register_temporary(const std::string& path);
void release_temporary(int slot);

}  // namespace bumpwave
