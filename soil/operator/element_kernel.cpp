#include "operator/element_kernel.h"

#include <cmath>

namespace soil {
namespace {

constexpr int W = kernel_lanes;

// g_d = d u / d xi_d at every point and lane ([point W + lane]).
template <int n>
inline void reference_gradient(const double* D, const double* u, double* g0, double* g1,
                               double* g2) {
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        double a[W] = {}, b[W] = {}, c[W] = {};
        for (int m = 0; m < n; ++m) {
          const double di = D[i * n + m], dj = D[j * n + m], dk = D[k * n + m];
          const double* ua = u + (m + n * (j + n * k)) * W;
          const double* ub = u + (i + n * (m + n * k)) * W;
          const double* uc = u + (i + n * (j + n * m)) * W;
          for (int l = 0; l < W; ++l) a[l] += di * ua[l], b[l] += dj * ub[l], c[l] += dk * uc[l];
        }
        const int q = (i + n * (j + n * k)) * W;
        for (int l = 0; l < W; ++l) g0[q + l] = a[l], g1[q + l] = b[l], g2[q + l] = c[l];
      }
}

// The transpose: f = sum_d D_d^T p_d.
template <int n>
inline void reference_divergence(const double* D, const double* p0, const double* p1,
                                 const double* p2, double* f) {
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        double s[W] = {};
        for (int m = 0; m < n; ++m) {
          const double di = D[m * n + i], dj = D[m * n + j], dk = D[m * n + k];
          const double* pa = p0 + (m + n * (j + n * k)) * W;
          const double* pb = p1 + (i + n * (m + n * k)) * W;
          const double* pc = p2 + (i + n * (j + n * m)) * W;
          for (int l = 0; l < W; ++l) s[l] += di * pa[l] + dj * pb[l] + dk * pc[l];
        }
        double* out = f + (i + n * (j + n * k)) * W;
        for (int l = 0; l < W; ++l) out[l] = s[l];
      }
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
                         const double (&G)[3][3][W], double (&S)[3][3][W]) {
  const long Q = static_cast<long>(q) * W;
  const double* L = b.layer + o;
  const double* n[3] = {L, L + Q, L + 2 * Q};
  const double *d = L + 3 * Q, *a = L + 4 * Q, *ed = L + 5 * Q, *ea = L + 6 * Q;
  float* M = b.memory + o;
  const double h = 0.5 * b.dt;
  double Gn[3][W];
  for (int c = 0; c < 3; ++c)
    for (int l = 0; l < W; ++l)
      Gn[c][l] = G[c][0][l] * n[0][l] + G[c][1][l] * n[1][l] + G[c][2][l] * n[2][l];
  double eps[6][W];
  for (int s = 0; s < 6; ++s) {
    const int i = sym_i[s], j = sym_j[s];
    float* phi = M + s * Q;
    float* psi = M + (6 + s) * Q;
    for (int l = 0; l < W; ++l) {
      const double sym = 0.5 * (G[i][j][l] + G[j][i][l]);
      const double xp = 0.5 * (Gn[i][l] * n[j][l] + Gn[j][l] * n[i][l]), xq = sym - xp;
      const double p_now = phi[l] + h * xp, q_now = psi[l] + h * xq;
      phi[l] = static_cast<float>(ed[l] * (p_now + h * xp));
      psi[l] = static_cast<float>(ea[l] * (q_now + h * xq));
      eps[s][l] = sym - d[l] * p_now - a[l] * q_now;
    }
  }
  double sigma[6][W], s1[6][W], s2[6][W];
  for (int s = 0; s < 6; ++s) {
    float* first = M + (12 + s) * Q;
    float* second = M + (18 + s) * Q;
    for (int l = 0; l < W; ++l) {
      const double trace = lambda[o + l] * (eps[0][l] + eps[1][l] + eps[2][l]);
      sigma[s][l] = 2 * mu[o + l] * eps[s][l] + (s < 3 ? trace : 0.0);
      s1[s][l] = first[l] + h * sigma[s][l];
      first[l] = static_cast<float>(s1[s][l] + h * sigma[s][l]);
      s2[s][l] = second[l] + h * s1[s][l];
      second[l] = static_cast<float>(s2[s][l] + h * s1[s][l]);
    }
  }
  // S1 (alpha P + beta Q) = beta S1 + (alpha - beta) (S1 n) n^T.
  constexpr int at[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};
  for (int i = 0; i < 3; ++i) {
    double s1n[W], s2n[W];
    for (int l = 0; l < W; ++l) {
      s1n[l] = s1[at[i][0]][l] * n[0][l] + s1[at[i][1]][l] * n[1][l] + s1[at[i][2]][l] * n[2][l];
      s2n[l] = s2[at[i][0]][l] * n[0][l] + s2[at[i][1]][l] * n[1][l] + s2[at[i][2]][l] * n[2][l];
    }
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < W; ++l) {
        const double beta1 = d[l] + a[l], beta2 = d[l] * a[l];
        const double gap1 = 2 * a[l] - beta1, gap2 = a[l] * a[l] - beta2;
        S[i][j][l] = sigma[at[i][j]][l] + beta1 * s1[at[i][j]][l] + gap1 * s1n[l] * n[j][l] +
                     beta2 * s2[at[i][j]][l] + gap2 * s2n[l] * n[j][l];
      }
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
                             const double* mu, const double (&G)[3][3][W], double (&S)[3][3][W]) {
  const long Q = static_cast<long>(q) * W;
  const double* L = b.layer + o;
  const double* d[3] = {L, L + Q, L + 2 * Q};
  const double* e[3] = {L + 3 * Q, L + 4 * Q, L + 5 * Q};
  float* M = b.memory + o;
  const double h = 0.5 * b.dt, leak = std::exp(-b.layer_shift * b.dt);
  double stretched[3][3][W];
  for (int c = 0; c < 3; ++c)
    for (int j = 0; j < 3; ++j) {
      float* phi = M + (3 * c + j) * Q;
      for (int l = 0; l < W; ++l) {
        const double now = phi[l] + h * G[c][j][l];
        phi[l] = static_cast<float>(e[j][l] * (now + h * G[c][j][l]));
        stretched[c][j][l] = G[c][j][l] - d[j][l] * now;
      }
    }
  double sigma[6][W], s1[6][W], s2[6][W];
  for (int s = 0; s < 6; ++s) {
    const int i = sym_i[s], j = sym_j[s];
    float* first = M + (9 + s) * Q;
    float* second = M + (15 + s) * Q;
    for (int l = 0; l < W; ++l) {
      const double trace =
          lambda[o + l] * (stretched[0][0][l] + stretched[1][1][l] + stretched[2][2][l]);
      sigma[s][l] = mu[o + l] * (stretched[i][j][l] + stretched[j][i][l]) + (s < 3 ? trace : 0.0);
      s1[s][l] = first[l] + h * sigma[s][l];
      first[l] = static_cast<float>(leak * (s1[s][l] + h * sigma[s][l]));
      s2[s][l] = second[l] + h * s1[s][l];
      second[l] = static_cast<float>(leak * (s2[s][l] + h * s1[s][l]));
    }
  }
  constexpr int at[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};
  for (int j = 0; j < 3; ++j) {
    const double* da = d[(j + 1) % 3];
    const double* db = d[(j + 2) % 3];
    for (int i = 0; i < 3; ++i)
      for (int l = 0; l < W; ++l)
        S[i][j][l] = sigma[at[i][j]][l] + (da[l] + db[l]) * s1[at[i][j]][l] +
                     da[l] * db[l] * s2[at[i][j]][l];
  }
}

// One instantiation per layer form, so that each keeps its own code (and its rounding).
template <int n, bool box_layer>
void batch_forces(const KernelBatch& b) {
  constexpr int q = n * n * n;
  alignas(64) double u[3][q * W], g[3][3][q * W];
  const double* D = b.derivative;
  const int* nodes = b.nodes;
  for (int c = 0; c < 3; ++c) {
    for (int p = 0; p < q; ++p)
      for (int l = 0; l < W; ++l) {
        const long e = b.stride * (3L * nodes[l * q + p] + c);
        u[c][p * W + l] = b.x[e] - (b.z && !b.scale ? b.uniform_scale * b.z[e] : 0.0);
      }
    reference_gradient<n>(D, u[c], g[c][0], g[c][1], g[c][2]);
  }
  if (b.z && b.scale)  // the layers' damping differs: the memory field's gradient, scaled
    for (int c = 0; c < 3; ++c) {
      alignas(64) double gz[3][q * W];
      for (int p = 0; p < q; ++p)
        for (int l = 0; l < W; ++l) u[c][p * W + l] = b.z[b.stride * (3L * nodes[l * q + p] + c)];
      reference_gradient<n>(D, u[c], gz[0], gz[1], gz[2]);
      for (int d = 0; d < 3; ++d)
        for (int p = 0; p < q * W; ++p) g[c][d][p] -= b.scale[p] * gz[d][p];
    }
  const double* B = b.geometry;
  const double* lambda = B + 9 * q * W;
  const double* mu = B + 10 * q * W;
  for (int p = 0; p < q; ++p) {
    const int o = p * W;
    double G[3][3][W];  // w det J du_c/dx_j
    for (int c = 0; c < 3; ++c)
      for (int j = 0; j < 3; ++j)
        for (int l = 0; l < W; ++l)
          G[c][j][l] = g[c][0][o + l] * B[j * q * W + o + l] +
                       g[c][1][o + l] * B[(3 + j) * q * W + o + l] +
                       g[c][2][o + l] * B[(6 + j) * q * W + o + l];
    double S[3][3][W];
    if (box_layer) {
      box_layer_stress(b, q, o, lambda, mu, G, S);
    } else if (b.layer) {
      layer_stress(b, q, o, lambda, mu, G, S);
    } else {
      double trace[W];
      for (int l = 0; l < W; ++l) trace[l] = lambda[o + l] * (G[0][0][l] + G[1][1][l] + G[2][2][l]);
      for (int c = 0; c < 3; ++c)
        for (int j = 0; j < 3; ++j)
          for (int l = 0; l < W; ++l)
            S[c][j][l] = mu[o + l] * (G[c][j][l] + G[j][c][l]) + (c == j ? trace[l] : 0.0);
    }
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d)
        for (int l = 0; l < W; ++l)
          g[c][d][o + l] = S[c][0][l] * B[(3 * d) * q * W + o + l] +
                           S[c][1][l] * B[(3 * d + 1) * q * W + o + l] +
                           S[c][2][l] * B[(3 * d + 2) * q * W + o + l];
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
