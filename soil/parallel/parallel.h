#pragma once
// The processes a soilfe run is shared among (MPI), and the one exchange the stepping needs:
// each process sends its elements' shares of the forces on nodes that other processes also
// touch. Without MPI_Init (the tests, a plain `soilfe`), one process, and nothing is sent.
#include <string>
#include <vector>

namespace soil {

struct Processes {
  int rank = 0, size = 1;
  bool root() const { return rank == 0; }
};

Processes world();

// One buffer to and one from each neighbour, sizes known to both sides in advance.
struct Exchange {
  int neighbour;
  std::vector<double> send, receive;
};
void exchange(std::vector<Exchange>& with);

// The lowest rank for which `mine` holds (size when none does).
int lowest_rank_where(bool mine);

// Each entry's lowest rank for which `mine` holds there (one collective for all).
std::vector<int> lowest_ranks_where(const std::vector<char>& mine);

// The largest of `value` over the processes, on every process.
double max_over_processes(double value);

// The sum over the processes of `count` values, on every process (in place).
void sum_over_processes(double* values, long count);

// The sum over the processes of `values`, on the root (the others' left as they were).
void sum_to_root(std::vector<double>& values);

// The root's `text` on every process; a no-op on one process. Also a barrier: each process
// returns once the root has reached it.
std::string text_from_root(const std::string& text);

// Returns once every process has reached it.
void wait_for_all();

// Sends `values` from process `from` to the root (in place there); a no-op on one process.
void send_to_root(std::vector<double>& values, int from);

}  // namespace soil
