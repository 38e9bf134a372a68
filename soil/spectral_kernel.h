#pragma once
// The spectral elements' work, by sum factorisation on the (p+1)^3 GLL points of each element
// (the stress at each point from the gradient, then its divergence), for a batch of
// `kernel_lanes` elements at once: every operation runs across the batch, so that it maps onto
// the machine's vector instructions whatever the order. Plain arrays only: this translation
// unit is built for those instructions, and Eigen's types would then disagree in alignment
// with the other translation units.
namespace soil {

constexpr int kernel_lanes = 8;

struct KernelBatch {
  const double* derivative;  // D(i, m) at [i n + m]
  // 11 arrays of n^3 points x lanes ([(a n^3 + point) lanes + lane]): B(k, j) = w det J
  // dxi_k / dx_j at a = 3 k + j, then lambda / (w det J), mu / (w det J).
  const double* geometry;
  const double* scale;  // damping scale per point and lane, or null: uniform_scale
  double uniform_scale;
  const int* nodes;  // per lane, its n^3 node numbers (lanes past `count` repeat the last)
  int count;         // real elements in the batch
  const double* x;   // fields, 3 DOFs per node, `stride` apart; z may be null
  const double* z;
  long stride;
  double* out;  // per lane, 3 arrays of n^3 forces (lane after lane)
};

using BatchKernel = void (*)(const KernelBatch&);

// The kernel for n = p + 1 points per direction (2 to 9); null for any other.
BatchKernel batch_kernel(int points_per_direction);

}  // namespace soil
