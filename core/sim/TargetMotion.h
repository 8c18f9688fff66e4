#pragma once
// The true target's deterministic motion over one step (MODEL.md 2 and 11.3): nearly constant
// velocity, or, during a scheduled manoeuvre, the exact constant-turn-rate motion with an
// acceleration along the track. The process noise is added by the caller.
#include "model/Scenario.h"

#include <optional>

namespace msts {

// The manoeuvre of `target` acting on the step that ends at tS: start < tS <= start + duration.
std::optional<Manoeuvre> manoeuvreAt(const Target &target, double tS);

// x_k from x_k-1 over dt with turn rate omega (rad/s, counter-clockwise) and acceleration a:
// v' = Rot(omega dt) v (|v| + a dt) / |v|, p' = p + sin(omega dt)/omega v + (1 - cos(omega dt))/omega
// perp(v) (p + v dt when omega = 0) + 0.5 a dt^2 along v; the speed never below 0.
Vec4 manoeuvreStep(const Vec4 &x, double omegaRadPerS, double accelMps2, double dtS);

// The deterministic part of the truth's step ending at tS: manoeuvreStep during a manoeuvre,
// A x (nearly constant velocity) otherwise.
Vec4 truthStep(const Target &target, const Vec4 &x, double tS, double dtS, const Mat4 &A);

} // namespace msts
