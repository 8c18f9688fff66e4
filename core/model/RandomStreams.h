#pragma once
// Reproducible randomness (FORMATS.md "Determinism"): every random quantity has its own stream,
// derived from (seed, run index, stream kind, indices) through std::seed_seq into std::mt19937_64.
// Both are specified to the bit by the C++ standard; the uniform and normal transforms are written
// here because the standard library's distributions differ between implementations.
#include <cstdint>
#include <initializer_list>
#include <random>

namespace msts {

enum class StreamKind : std::uint32_t {
    TargetTruth = 1,      // indices: target
    MeasurementNoise = 2, // indices: target, transmitter, receiver
    RandomPolicy = 3,     // indices: receiver
    InitialEstimate = 4,  // indices: target
};

class RandomStream {
public:
    RandomStream(std::uint64_t seed, std::uint64_t runIndex, StreamKind kind, std::initializer_list<std::uint32_t> indices);

    // Uniform on [0, 1) with 53 random bits.
    double uniform();
    // Uniform on [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Standard normal (Box-Muller; the pair's second value is kept for the next call).
    double normal();

private:
    std::mt19937_64 m_engine;
    double m_spare = 0.0;
    bool m_hasSpare = false;
};

} // namespace msts
