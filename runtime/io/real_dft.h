#pragma once
// The discrete Fourier transform of a real series of any length, and its inverse: Eigen's FFT
// (kissfft) where the length's prime factors are small, Bluestein's chirp-z (the same sums as
// a convolution through a transform of 5-smooth length) where a large prime factor would make
// kissfft O(n p): a series of 2 x 3701 samples had taken 120 times one of 7400.
#include <complex>
#include <vector>

namespace bumpwave {

// X[k] = sum_j x[j] exp(-2 pi i j k / n), k = 0 .. n/2.
std::vector<std::complex<double>> real_dft(const std::vector<double>& x);

// x[j] = (1/n) sum_k X[k] exp(2 pi i j k / n) over the whole spectrum, its upper half the
// conjugate of the given lower half (n/2 + 1 values).
std::vector<double> inverse_real_dft(const std::vector<std::complex<double>>& half, std::size_t n);

}  // namespace bumpwave
