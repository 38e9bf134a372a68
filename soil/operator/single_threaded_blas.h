#pragma once
// CHOLMOD's supernodal factor and solve run in BLAS, whose threads split sums differently for
// each count: on one thread its results are the same bit for bit whatever the number of
// processes and threads (docs/soil-engine.md). BLAS is not used elsewhere; OpenMP's own count
// is kept. A no-op with a BLAS other than OpenBLAS.
namespace soil {

void single_threaded_blas();

}  // namespace soil
