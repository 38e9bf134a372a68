#include "io/real_dft.h"

#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/FFT>

namespace bumpwave {
namespace {

using Complex = std::complex<double>;

// Above this prime factor, Bluestein's (kissfft's generic butterfly is O(n p)).
constexpr std::size_t largest_direct_factor = 64;

std::size_t largest_prime_factor(std::size_t n) {
  std::size_t largest = 1;
  for (std::size_t p = 2; p * p <= n; ++p)
    while (n % p == 0) largest = p, n /= p;
  return n > 1 ? n : largest;
}

std::size_t smooth_length_from(std::size_t least) {
  for (std::size_t n = least;; ++n) {
    std::size_t m = n;
    for (std::size_t f : {2, 3, 5})
      while (m % f == 0) m /= f;
    if (m == 1) return n;
  }
}

// Z[k] = sum_j z[j] exp(-2 pi i j k / N) by Bluestein: j k = (j^2 + k^2 - (k - j)^2) / 2, so
// Z[k] = c[k] sum_j (z[j] c[j]) conj(c[k - j]) with the chirp c[j] = exp(-i pi j^2 / N), its
// angle from j^2 mod 2N (exact in integers).
std::vector<Complex> bluestein(const std::vector<Complex>& z) {
  const std::size_t N = z.size(), M = smooth_length_from(2 * N - 1);
  std::vector<Complex> chirp(N), a(M, 0.0), b(M, 0.0);
  for (std::size_t j = 0; j < N; ++j) {
    const auto square = static_cast<double>((j * j) % (2 * N));
    chirp[j] = std::polar(1.0, -std::numbers::pi * square / static_cast<double>(N));
  }
  for (std::size_t j = 0; j < N; ++j) a[j] = z[j] * chirp[j];
  b[0] = std::conj(chirp[0]);
  for (std::size_t j = 1; j < N; ++j) b[j] = b[M - j] = std::conj(chirp[j]);
  Eigen::FFT<double> fft;
  std::vector<Complex> A, B, convolution;
  fft.fwd(A, a);
  fft.fwd(B, b);
  for (std::size_t k = 0; k < M; ++k) A[k] *= B[k];
  fft.inv(convolution, A);
  std::vector<Complex> out(N);
  for (std::size_t k = 0; k < N; ++k) out[k] = chirp[k] * convolution[k];
  return out;
}

}  // namespace

std::vector<Complex> real_dft(const std::vector<double>& x) {
  if (x.empty()) return {};
  if (largest_prime_factor(x.size()) <= largest_direct_factor) {
    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    std::vector<Complex> spectrum;
    fft.fwd(spectrum, x);
    return spectrum;
  }
  std::vector<Complex> full = bluestein(std::vector<Complex>(x.begin(), x.end()));
  full.resize(x.size() / 2 + 1);
  return full;
}

std::vector<double> inverse_real_dft(const std::vector<Complex>& half, std::size_t n) {
  if (half.size() != n / 2 + 1)
    throw std::invalid_argument("inverse_real_dft: n / 2 + 1 values of the spectrum are needed");
  if (largest_prime_factor(n) <= largest_direct_factor) {
    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    std::vector<double> x;
    fft.inv(x, half, static_cast<Eigen::Index>(n));
    return x;
  }
  // x = Re(DFT(conj X)) / n over the Hermitian whole.
  std::vector<Complex> whole(n);
  for (std::size_t k = 0; k < n; ++k) whole[k] = k < half.size() ? std::conj(half[k]) : half[n - k];
  const std::vector<Complex> transformed = bluestein(whole);
  std::vector<double> x(n);
  for (std::size_t j = 0; j < n; ++j) x[j] = transformed[j].real() / static_cast<double>(n);
  return x;
}

}  // namespace bumpwave
