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
  // The perfectly matched layer's stress (perfectly_matched_layer.h) where non-null: per point
  // and lane, layer_arrays of profile (n_x, n_y, n_z, d, a, exp(-d dt), exp(-a dt)) and
  // layer_memory_arrays of memory, advanced by one step of dt in each call. The memory is in
  // single precision: it enters the layer's stress only, and halves the kernel's traffic.
  const double* layer = nullptr;
  float* memory = nullptr;
  double dt = 0;
  // A box's layer (axes stretched each on its own, frequency shift w0 = layer_shift): profile
  // (d_x, d_y, d_z, exp(-(d_x + w0) dt), exp(-(d_y + w0) dt), exp(-(d_z + w0) dt), unused)
  // and 21 of the memory arrays.
  bool layer_axes = false;
  double layer_shift = 0;
};

constexpr int layer_arrays = 7;
constexpr int layer_memory_arrays = 24;

using BatchKernel = void (*)(const KernelBatch&);

// The kernel for n = p + 1 points per direction (2 to 9); null for any other.
BatchKernel batch_kernel(int points_per_direction);

}  // namespace soil
