#pragma once
// Frequency content of a receiver's velocity: the amplitude spectrum |V(f)| (a direct
// Fourier sum at the given frequencies, [m/s * s]) and the RMS velocity in 1/3-octave bands
// (IEC 61260 base-10 centres 10^(k/10) Hz), from Parseval's theorem over the record.
#include <complex>
#include <functional>
#include <vector>

namespace bumpwave {

struct Band {
  double centre, lower, upper;  // [Hz]
  double rms;                   // RMS velocity in the band over the record [m/s]
};

// |sum v(t_i) exp(-2 pi i f t_i) dt| at each frequency; samples at a fixed step dt.
std::vector<double> amplitude_spectrum(const std::vector<double>& signal, double dt,
                                       const std::vector<double>& frequencies);

// The signal low-passed without phase shift: padded with zeros to twice its length, its Fourier
// sum kept below 0.8 f_c, cut above f_c, a cosine taper between. PPV is read from this (the
// band the mesh resolves; content above it is the mesh's, not the ground's).
std::vector<double> low_pass(const std::vector<double>& signal, double dt, double cutoff_hz);
// That filter's gain at f: 1 to 0.8 f_c, a cosine taper to 0 at f_c.
double low_pass_gain(double f, double cutoff_hz);

// The signal through a linear filter of frequency response H(f), applied in the frequency
// domain: padded with zeros to twice its length (no wrap-around), its Fourier sum at each
// f < f_stop multiplied by H(f) (nothing kept from f_stop on), summed back.
std::vector<double> filtered(const std::vector<double>& signal, double dt,
                             const std::function<std::complex<double>(double)>& response,
                             double f_stop);

// 1/3-octave bands from the one holding f_low to the one holding f_high.
std::vector<Band> third_octave_bands(const std::vector<double>& signal, double dt, double f_low,
                                     double f_high);

}  // namespace bumpwave
