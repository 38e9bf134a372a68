#pragma once
// The programs a prediction runs, started from argument vectors (no shell between): their
// output to the terminal, to a log, to both (as tee), or discarded. A SIGINT or SIGTERM the
// driver receives meanwhile (recorded by io/interruption.h) is forwarded to the running
// children, they are waited for, and Interrupted is thrown so that unwinding removes the
// staged outputs.
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace bumpwave::driver {

struct Command {
  explicit Command(std::vector<std::string> arguments) : argv(std::move(arguments)) {}
  std::vector<std::string> argv;
  std::string name;     // in messages (empty: argv[0]'s file name)
  std::string out;      // stdout: empty inherited, else this file (/dev/null to discard)
  bool append = false;  // to `out`, instead of replacing it
  bool tee = false;     // `out` gets a copy of stdout, the terminal the rest
  std::string err;      // stderr: empty inherited, else appended to this file
};

// Thrown once the driver received SIGINT or SIGTERM and its children have ended.
struct Interrupted : std::runtime_error {
  explicit Interrupted(int signal);
  int signal;
};

// A program failed: its name and exit status, with where to look.
struct CommandFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs one command to its end: its exit status (128 + N when killed by signal N).
int run(const Command& command);
// Runs it and throws CommandFailed naming it when it fails.
void run_or_fail(const Command& command);

// Runs the jobs, each a sequence of commands (stopping at its first failure), at most
// `parallel` at a time: each job's exit status, 0 when all its commands succeeded.
// `on_end` is told of each job as it ends (its index and status).
std::vector<int> run_jobs(const std::vector<std::vector<Command>>& jobs, int parallel,
                          const std::function<void(std::size_t, int)>& on_end = {});

// The cores this process may run on (as nproc counts them).
int cores();
// --jobs: `text` a whole number from 1, or empty for the cores; throws std::invalid_argument.
int jobs_of(const std::string& text);
// The program NAME on PATH, or empty.
std::string on_path(const std::string& name);

}  // namespace bumpwave::driver
