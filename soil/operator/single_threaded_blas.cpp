#include "operator/single_threaded_blas.h"

#include <omp.h>

// OpenBLAS's, when it is the BLAS (weak: absent with another BLAS).
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

namespace soil {

void single_threaded_blas() {
  if (!openblas_set_num_threads) return;
  const int threads = omp_get_max_threads();
  openblas_set_num_threads(1);
  omp_set_num_threads(threads);
}

}  // namespace soil
