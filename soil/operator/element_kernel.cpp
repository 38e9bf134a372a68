#include "operator/element_kernel.h"

#include <cmath>

namespace soil {
namespace {

constexpr int W = kernel_lanes;

// A batch's lanes as one value: GCC's vector extension, so that every operation across the lanes
// is one vector instruction (left to the loop vectoriser, the sums along the reference
// directions had come out scalar, lane by lane).
using Lanes = double __attribute__((vector_size(W * sizeof(double))));
// Without AVX-512, GCC notes that passing such values changes the ABI: these functions are
// this file's own (and inlined), so no other code sees it.
#pragma GCC diagnostic ignored "-Wpsabi"

inline Lanes load(const double* p) {
  Lanes v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, const Lanes& v) {
  __builtin_memcpy(p, &v, sizeof v);
}
// The layer's memory, in single precision (rounded to nearest on the way back).
using SingleLanes = float __attribute__((vector_size(W * sizeof(float))));
inline Lanes load(const float* p) {
  SingleLanes v;
  __builtin_memcpy(&v, p, sizeof v);
  return __builtin_convertvector(v, Lanes);
}
inline void store(float* p, const Lanes& v) {
  const SingleLanes f = __builtin_convertvector(v, SingleLanes);
  __builtin_memcpy(p, &f, sizeof f);
}

// One line of n points (from `first`, `stride` apart): out_i = sum_m D(i, m) in_m, or with
// D's transpose, added to what out holds when `add`. The line's points are held in registers
// while its n sums are formed.
template <int n, bool transpose, bool add>
inline void line_sums(const double* D, const double* in, double* out, int first, int stride) {
  Lanes v[n];
  for (int m = 0; m < n; ++m) v[m] = load(in + (first + m * stride) * W);
  for (int i = 0; i < n; ++i) {
    double* o = out + (first + i * stride) * W;
    Lanes s = add ? load(o) : Lanes{};
    for (int m = 0; m < n; ++m) s += (transpose ? D[m * n + i] : D[i * n + m]) * v[m];
    store(o, s);
  }
}

// g_d = d u / d xi_d at every point and lane ([point W + lane]), line by line along each
// direction.
template <int n>
inline void reference_gradient(const double* D, const double* u, double* g0, double* g1,
                               double* g2) {
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      line_sums<n, false, false>(D, u, g0, n * (b + n * a), 1);  // along i (j = b, k = a)
      line_sums<n, false, false>(D, u, g1, b + n * n * a, n);    // along j (i = b, k = a)
      line_sums<n, false, false>(D, u, g2, b + n * a, n * n);    // along k (i = b, j = a)
    }
}

// The transpose: f = sum_d D_d^T p_d, the three directions one after another.
template <int n>
inline void reference_divergence(const double* D, const double* p0, const double* p1,
                                 const double* p2, double* f) {
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) line_sums<n, true, false>(D, p0, f, n * (b + n * a), 1);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) line_sums<n, true, true>(D, p1, f, b + n * n * a, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) line_sums<n, true, true>(D, p2, f, b + n * a, n * n);
}

// Symmetric tensors as 6 numbers: xx, yy, zz, xy, yz, zx.
constexpr int sym_i[6] = {0, 1, 2, 0, 1, 2}, sym_j[6] = {0, 1, 2, 1, 2, 0};

// The layer's stress at point o of every lane, from the weighted gradient G (w det J du_c/dx_j),
// into S (unsymmetric: sigma~ (s_t^2 P + s_r s_t Q) in the time domain):
//   eps~ = sym G - d Phi - a Psi,  Phi' = sym(G P) - d Phi,  Psi' = sym(G Q) - a Psi,
//   sigma~ = C : eps~,  T = sigma~ + S1 (2a P + (d+a) Q) + S2 (a^2 P + d a Q),
// S1 and S2 the first and second time integrals of sigma~. The trapezoidal rule throughout
// (exact exponential decay for Phi and Psi), each variable kept half a step ahead
// (X~ = X(t) + dt/2 x(t) for X' = x), so that the previous rates need no storage.
inline void layer_stress(const KernelBatch& b, int q, int o, const double* lambda, const double* mu,
                         const Lanes (&G)[3][3], Lanes (&S)[3][3]) {
  const long Q = static_cast<long>(q) * W;
  const double* L = b.layer + o;
  const Lanes n[3] = {load(L), load(L + Q), load(L + 2 * Q)};
  const Lanes d = load(L + 3 * Q), a = load(L + 4 * Q), ed = load(L + 5 * Q), ea = load(L + 6 * Q);
  float* M = b.memory + o;
  const double h = 0.5 * b.dt;
  Lanes Gn[3];
  for (int c = 0; c < 3; ++c) Gn[c] = G[c][0] * n[0] + G[c][1] * n[1] + G[c][2] * n[2];
  Lanes eps[6];
  for (int s = 0; s < 6; ++s) {
    const int i = sym_i[s], j = sym_j[s];
    float* phi = M + s * Q;
    float* psi = M + (6 + s) * Q;
    const Lanes sym = 0.5 * (G[i][j] + G[j][i]);
    const Lanes xp = 0.5 * (Gn[i] * n[j] + Gn[j] * n[i]), xq = sym - xp;
    const Lanes p_now = load(phi) + h * xp, q_now = load(psi) + h * xq;
    store(phi, ed * (p_now + h * xp));
    store(psi, ea * (q_now + h * xq));
    eps[s] = sym - d * p_now - a * q_now;
  }
  const Lanes lam = load(lambda + o), m = load(mu + o);
  const Lanes trace = lam * (eps[0] + eps[1] + eps[2]);
  Lanes sigma[6], s1[6], s2[6];
  for (int s = 0; s < 6; ++s) {
    float* first = M + (12 + s) * Q;
    float* second = M + (18 + s) * Q;
    sigma[s] = 2 * m * eps[s];
    if (s < 3) sigma[s] += trace;
    s1[s] = load(first) + h * sigma[s];
    store(first, s1[s] + h * sigma[s]);
    s2[s] = load(second) + h * s1[s];
    store(second, s2[s] + h * s1[s]);
  }
  // S1 (alpha P + beta Q) = beta S1 + (alpha - beta) (S1 n) n^T.
  constexpr int at[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};
  const Lanes beta1 = d + a, beta2 = d * a;
  const Lanes gap1 = 2 * a - beta1, gap2 = a * a - beta2;
  for (int i = 0; i < 3; ++i) {
    const Lanes s1n = s1[at[i][0]] * n[0] + s1[at[i][1]] * n[1] + s1[at[i][2]] * n[2];
    const Lanes s2n = s2[at[i][0]] * n[0] + s2[at[i][1]] * n[1] + s2[at[i][2]] * n[2];
    for (int j = 0; j < 3; ++j)
      S[i][j] = sigma[at[i][j]] + beta1 * s1[at[i][j]] + gap1 * s1n * n[j] + beta2 * s2[at[i][j]] +
                gap2 * s2n * n[j];
  }
}

// A box's layer (axes stretched each on its own, frequency-shifted: s_k = 1 + d_k / (w0 + i w))
// at point o, into S = sigma~ det(L) L^-1:
//   (G L^-1)_cj = G_cj - d_j Phi_cj,  Phi_cj' = G_cj - (d_j + w0) Phi_cj,   eps~ = sym(G L^-1),
//   sigma~ = C : eps~,  T_ij = sigma~_ij + alpha_j S1_ij + beta_j S2_ij,
// alpha_j and beta_j the sum and product of the other two axes' d, S1' = sigma~ - w0 S1 and
// S2' = S1 - w0 S2 (leaky integrals: a held stress no longer makes them grow), and the same
// trapezoidal rule with each variable half a step ahead.
inline void box_layer_stress(const KernelBatch& b, int q, int o, const double* lambda,
                             const double* mu, const Lanes (&G)[3][3], Lanes (&S)[3][3]) {
  const long Q = static_cast<long>(q) * W;
  const double* L = b.layer + o;
  const Lanes d[3] = {load(L), load(L + Q), load(L + 2 * Q)};
  const Lanes e[3] = {load(L + 3 * Q), load(L + 4 * Q), load(L + 5 * Q)};
  float* M = b.memory + o;
  const double h = 0.5 * b.dt, leak = std::exp(-b.layer_shift * b.dt);
  Lanes stretched[3][3];
  for (int c = 0; c < 3; ++c)
    for (int j = 0; j < 3; ++j) {
      float* phi = M + (3 * c + j) * Q;
      const Lanes now = load(phi) + h * G[c][j];
      store(phi, e[j] * (now + h * G[c][j]));
      stretched[c][j] = G[c][j] - d[j] * now;
    }
  const Lanes lam = load(lambda + o), m = load(mu + o);
  const Lanes trace = lam * (stretched[0][0] + stretched[1][1] + stretched[2][2]);
  Lanes sigma[6], s1[6], s2[6];
  for (int s = 0; s < 6; ++s) {
    const int i = sym_i[s], j = sym_j[s];
    float* first = M + (9 + s) * Q;
    float* second = M + (15 + s) * Q;
    sigma[s] = m * (stretched[i][j] + stretched[j][i]);
    if (s < 3) sigma[s] += trace;
    s1[s] = load(first) + h * sigma[s];
    store(first, leak * (s1[s] + h * sigma[s]));
    s2[s] = load(second) + h * s1[s];
    store(second, leak * (s2[s] + h * s1[s]));
  }
  constexpr int at[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};
  for (int j = 0; j < 3; ++j) {
    const Lanes da = d[(j + 1) % 3], db = d[(j + 2) % 3];
    for (int i = 0; i < 3; ++i)
      S[i][j] = sigma[at[i][j]] + (da + db) * s1[at[i][j]] + da * db * s2[at[i][j]];
  }
}

// One instantiation per layer form, so that each keeps its own code (and its rounding).
template <int n, bool box_layer>
void batch_forces(const KernelBatch& b) {
  constexpr int q = n * n * n;
  alignas(64) double u[3][q * W], g[3][3][q * W];
  const double* D = b.derivative;
  const int* nodes = b.nodes;
  // Each point's first DOF in the fields, per lane.
  alignas(64) long at[q * W];
  for (int p = 0; p < q; ++p)
    for (int l = 0; l < W; ++l) at[p * W + l] = b.stride * 3L * nodes[l * q + p];
  const long stride = b.stride;
  if (b.z && !b.scale) {
    const double s = b.uniform_scale;
    for (int p = 0; p < q * W; ++p)
      for (int c = 0; c < 3; ++c) u[c][p] = b.x[at[p] + c * stride] - s * b.z[at[p] + c * stride];
  } else {
    for (int p = 0; p < q * W; ++p)
      for (int c = 0; c < 3; ++c) u[c][p] = b.x[at[p] + c * stride];
  }
  for (int c = 0; c < 3; ++c) reference_gradient<n>(D, u[c], g[c][0], g[c][1], g[c][2]);
  if (b.z && b.scale)  // the layers' damping differs: the memory field's gradient, scaled
    for (int c = 0; c < 3; ++c) {
      alignas(64) double gz[3][q * W];
      for (int p = 0; p < q * W; ++p) u[c][p] = b.z[at[p] + c * stride];
      reference_gradient<n>(D, u[c], gz[0], gz[1], gz[2]);
      for (int d = 0; d < 3; ++d)
        for (int p = 0; p < q * W; ++p) g[c][d][p] -= b.scale[p] * gz[d][p];
    }
  const double* B = b.geometry;
  const double* lambda = B + 9 * q * W;
  const double* mu = B + 10 * q * W;
  for (int p = 0; p < q; ++p) {
    const int o = p * W;
    Lanes J[9];  // w det J dxi_k/dx_j at 3 k + j
    for (int i = 0; i < 9; ++i) J[i] = load(B + i * q * W + o);
    Lanes G[3][3];  // w det J du_c/dx_j
    for (int c = 0; c < 3; ++c) {
      const Lanes g0 = load(g[c][0] + o), g1 = load(g[c][1] + o), g2 = load(g[c][2] + o);
      for (int j = 0; j < 3; ++j) G[c][j] = g0 * J[j] + g1 * J[3 + j] + g2 * J[6 + j];
    }
    Lanes S[3][3];
    if (box_layer) {
      box_layer_stress(b, q, o, lambda, mu, G, S);
    } else if (b.layer) {
      layer_stress(b, q, o, lambda, mu, G, S);
    } else {
      const Lanes m = load(mu + o), trace = load(lambda + o) * (G[0][0] + G[1][1] + G[2][2]);
      for (int c = 0; c < 3; ++c)
        for (int j = 0; j < 3; ++j) S[c][j] = m * (G[c][j] + G[j][c]);
      for (int c = 0; c < 3; ++c) S[c][c] += trace;
    }
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d)
        store(g[c][d] + o, S[c][0] * J[3 * d] + S[c][1] * J[3 * d + 1] + S[c][2] * J[3 * d + 2]);
  }
  for (int c = 0; c < 3; ++c) {
    reference_divergence<n>(D, g[c][0], g[c][1], g[c][2], u[c]);
    for (int l = 0; l < b.count; ++l)
      for (int p = 0; p < q; ++p) b.out[(l * q + p) * 3 + c] = u[c][p * W + l];
  }
}

template <int n>
void batch_forces(const KernelBatch& b) {
  if (b.layer && b.layer_axes)
    batch_forces<n, true>(b);
  else
    batch_forces<n, false>(b);
}

}  // namespace

BatchKernel batch_kernel(int n) {
  switch (n) {
    case 2: return batch_forces<2>;
    case 3: return batch_forces<3>;
    case 4: return batch_forces<4>;
    case 5: return batch_forces<5>;
    case 6: return batch_forces<6>;
    case 7: return batch_forces<7>;
    case 8: return batch_forces<8>;
    case 9: return batch_forces<9>;
  }
  return nullptr;
}

}  // namespace soil
