#include "model/RandomStreams.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace msts {

RandomStream::RandomStream(std::uint64_t seed, std::uint64_t runIndex, StreamKind kind,
                           std::initializer_list<std::uint32_t> indices)
{
    // seed_seq takes 32-bit words: split the 64-bit values.
    std::vector<std::uint32_t> words{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                                     static_cast<std::uint32_t>(runIndex), static_cast<std::uint32_t>(runIndex >> 32),
                                     static_cast<std::uint32_t>(kind)};
    words.insert(words.end(), indices.begin(), indices.end());
    std::seed_seq sequence(words.begin(), words.end());
    m_engine.seed(sequence);
}

double RandomStream::uniform()
{
    return static_cast<double>(m_engine() >> 11) * 0x1.0p-53;
}

double RandomStream::normal()
{
    if (m_hasSpare) {
        m_hasSpare = false;
        return m_spare;
    }
    const double u1 = 1.0 - uniform(); // (0, 1]: the logarithm stays finite
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    m_spare = radius * std::sin(angle);
    m_hasSpare = true;
    return radius * std::cos(angle);
}

} // namespace msts
