#pragma once
// Which process steps which element: METIS's partition of the graph of the kernel's batches
// (8 consecutive elements, neighbours in the O-grid; batches adjacent when they share
// vertices), so that each process holds a compact, equal part and exchanges little. Every
// process computes the same partition from the same mesh (METIS is deterministic for a given
// seed), so none needs to be told the others' parts.
#include <vector>

#include "mesh/hemisphere_mesh.h"

namespace soil {

// The owner of each element among `parts` processes (all 0 for one), whole batches of
// `batch_width` consecutive elements (the kernel's lanes) to each. The batches that hold an
// element marked in `together` go to one process, as one vertex of the graph weighing
// `together_weight` elements more: the implicit elements' neighbourhood, whose system only
// that process then solves (its cost in element evaluations), the others taking more of the
// explicit elements meanwhile. Unless the plain partition, every process solving at a cost of
// `plain_weight` (default: together_weight), is estimated within 10 % as fast (or a process
// would be left without elements).
std::vector<int> partition_elements(const HexMesh& mesh, int parts, int batch_width,
                                    const std::vector<char>& together = {},
                                    double together_weight = 0, double plain_weight = -1);

}  // namespace soil
