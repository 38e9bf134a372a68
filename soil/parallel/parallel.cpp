#include "parallel/parallel.h"

#include <mpi.h>

namespace soil {

Processes world() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  if (!initialised || finalised) return {};
  Processes p;
  MPI_Comm_rank(MPI_COMM_WORLD, &p.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &p.size);
  return p;
}

void exchange(std::vector<Exchange>& with) {
  if (with.empty()) return;
  std::vector<MPI_Request> requests(2 * with.size());
  for (std::size_t i = 0; i < with.size(); ++i) {
    MPI_Irecv(with[i].receive.data(), static_cast<int>(with[i].receive.size()), MPI_DOUBLE,
              with[i].neighbour, 0, MPI_COMM_WORLD, &requests[2 * i]);
    MPI_Isend(with[i].send.data(), static_cast<int>(with[i].send.size()), MPI_DOUBLE,
              with[i].neighbour, 0, MPI_COMM_WORLD, &requests[2 * i + 1]);
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

int lowest_rank_where(bool mine) {
  const Processes p = world();
  int rank = mine ? p.rank : p.size;
  if (p.size == 1) return rank;
  int lowest = p.size;
  MPI_Allreduce(&rank, &lowest, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return lowest;
}

std::vector<int> lowest_ranks_where(const std::vector<char>& mine) {
  const Processes p = world();
  std::vector<int> rank(mine.size()), lowest(mine.size());
  for (std::size_t i = 0; i < mine.size(); ++i) rank[i] = mine[i] ? p.rank : p.size;
  if (p.size == 1) return rank;
  MPI_Allreduce(rank.data(), lowest.data(), static_cast<int>(rank.size()), MPI_INT, MPI_MIN,
                MPI_COMM_WORLD);
  return lowest;
}

double max_over_processes(double value) {
  if (world().size == 1) return value;
  double largest = value;
  MPI_Allreduce(&value, &largest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return largest;
}

std::string text_from_root(const std::string& text) {
  if (world().size == 1) return text;
  unsigned long length = text.size();
  MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG, 0, MPI_COMM_WORLD);
  std::string copy = world().root() ? text : std::string(length, '\0');
  MPI_Bcast(copy.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
  return copy;
}

void wait_for_all() {
  if (world().size > 1) MPI_Barrier(MPI_COMM_WORLD);
}

void sum_over_processes(double* values, long count) {
  if (world().size == 1) return;
  MPI_Allreduce(MPI_IN_PLACE, values, static_cast<int>(count), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

void sum_to_root(std::vector<double>& values) {
  const Processes p = world();
  if (p.size == 1) return;
  std::vector<double> sum(p.root() ? values.size() : 0);
  MPI_Reduce(values.data(), sum.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM, 0,
             MPI_COMM_WORLD);
  if (p.root()) values = std::move(sum);
}

void send_to_root(std::vector<double>& values, int from) {
  const Processes p = world();
  if (p.size == 1 || from == 0) return;
  if (p.rank == from)
    MPI_Send(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, 0, 1, MPI_COMM_WORLD);
  else if (p.root())
    MPI_Recv(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, from, 1, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
}

}  // namespace soil
