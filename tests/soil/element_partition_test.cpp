// The elements' partition among processes (parallel/element_partition.h) against counts by
// hand: whole batches of the kernel's lanes to each process, the parts balanced, and a group
// (the implicit elements' neighbourhood) kept on one process whose part is lighter by the
// group's extra weight (the solve only it does), or alone there when that weight is more than
// its share.
#include "parallel/element_partition.h"

#include <catch2/catch.hpp>

#include "mesh/box_mesh.h"

using namespace soil;

namespace {

constexpr int lanes = 8;

HexMesh lattice_box() {  // 20 x 20 x 10 cells of 1 m
  BoxSpec s;
  s.half_length = 10, s.half_width = 10, s.depth = 10;
  s.element_size = 1;
  return make_box_mesh(s);
}

// The cells whose centres lie below `limit` along `axis`.
std::vector<char> cells_before(const HexMesh& mesh, double limit, int axis = 0) {
  std::vector<char> marked(mesh.elements.size(), 0);
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    double c = 0;
    for (int v : mesh.elements[e]) c += mesh.nodes[v][axis] / 8;
    marked[e] = c < limit;
  }
  return marked;
}

std::vector<int> held(const std::vector<int>& owner, int parts) {
  std::vector<int> count(parts, 0);
  for (int o : owner) ++count[o];
  return count;
}

void require_whole_batches(const std::vector<int>& owner) {
  for (std::size_t e = 0; e < owner.size(); ++e) REQUIRE(owner[e] == owner[e - e % lanes]);
}

// The one owner of the marked elements (-1: more than one).
int owner_of(const std::vector<int>& owner, const std::vector<char>& marked) {
  int first = -2;
  for (std::size_t e = 0; e < owner.size(); ++e)
    if (marked[e]) {
      if (first == -2) first = owner[e];
      if (owner[e] != first) return -1;
    }
  return first;
}

}  // namespace

TEST_CASE("partition: whole batches, two parts of the mesh's half each") {
  const HexMesh mesh = lattice_box();
  const std::vector<int> owner = partition_elements(mesh, 2, lanes);
  require_whole_batches(owner);
  const std::vector<int> count = held(owner, 2);
  CHECK(count[0] == Approx(2000).epsilon(0.04));
  CHECK(count[1] == Approx(2000).epsilon(0.04));
}

TEST_CASE("partition: a group on one process, which takes fewer of the others by its weight") {
  const HexMesh mesh = lattice_box();
  const std::vector<char> group = cells_before(mesh, -7);  // 3 of 20 columns: 600 cells
  const double weight = 1000;                              // its solve, in element evaluations
  const std::vector<int> owner = partition_elements(mesh, 2, lanes, group, weight);
  require_whole_batches(owner);
  const int solver = owner_of(owner, group);
  REQUIRE(solver >= 0);
  // Balanced loads: the solver's elements plus the weight against the other's elements.
  const std::vector<int> count = held(owner, 2);
  CHECK(count[solver] + weight == Approx(2500).epsilon(0.04));
  CHECK(count[1 - solver] == Approx(2500).epsilon(0.04));
}

TEST_CASE("partition: a group heavier than its share alone on its process") {
  const HexMesh mesh = lattice_box();
  // 2 of 20 rows across the lattice's fastest axis (x): 400 cells in few batches.
  const std::vector<char> group = cells_before(mesh, -8, 1);
  // The group's batches (a batch holding one of its cells is the group's).
  std::vector<char> batch_of_group(group.size(), 0);
  for (std::size_t e = 0; e < group.size(); ++e)
    if (group[e]) batch_of_group[e - e % lanes] = 1;
  int cells = 0;
  for (std::size_t e = 0; e < group.size(); ++e) cells += batch_of_group[e - e % lanes];
  REQUIRE(cells < 1500);
  // With its solve the group weighs 4000 of 8000 - cells: more than its half, and well below
  // the plain partition's 2000 + 4000 - cells a process.
  const std::vector<int> owner = partition_elements(mesh, 2, lanes, group, 4000 - cells);
  const int solver = owner_of(owner, group);
  REQUIRE(solver >= 0);
  for (std::size_t e = 0; e < owner.size(); ++e)
    CHECK((owner[e] == solver) == bool(batch_of_group[e - e % lanes]));
}

TEST_CASE("partition: a group of nearly the whole mesh leaves the plain partition") {
  const HexMesh mesh = lattice_box();
  const std::vector<char> group = cells_before(mesh, 9);  // 19 of 20 columns
  CHECK(partition_elements(mesh, 2, lanes, group, 500) == partition_elements(mesh, 2, lanes));
}
