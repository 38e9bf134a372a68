#pragma once
// A test load for validation runs instead of a vehicle's load file.

namespace soil {

enum class PulseKind { hann, ricker, smoothed_step };

struct TestPulse {  // a vertical load on a small square patch, for validation runs
  PulseKind kind = PulseKind::hann;
  double amplitude = 0;  // [N], pressing down
  double duration = 0;   // Hann: T of P sin^2(pi t / T); smoothed step: rise time [s]
  double frequency = 0;  // Ricker: centre frequency f0 [Hz]
  double x = 0, y = 0, half_size = 0.1;
};

// The pulse's time function: its load is amplitude times this (Hann 0..1..0 over `duration`;
// Ricker centred at 1.5 / f0; smoothed step rising over `duration`).
double pulse_shape(const TestPulse& pulse, double t);

}  // namespace soil
