#include "ProgressReporter.h"

#include "CommandLine.h"

#include <cmath>
#include <utility>

#include <unistd.h>

namespace msts::cli {

std::string durationText(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0.0)
        return "?";
    const long long s = std::llround(seconds);
    if (s < 60)
        return format("%llds", s);
    if (s < 3600)
        return format("%lldm%02llds", s / 60, s % 60);
    return format("%lldh%02lldm", s / 3600, (s / 60) % 60);
}

ProgressReporter::ProgressReporter(std::string prefix)
    : m_prefix(std::move(prefix))
    , m_terminal(::isatty(2) == 1)
    , m_started(std::chrono::steady_clock::now())
{
}

void ProgressReporter::update(std::int64_t done, std::int64_t total)
{
    if (total <= 0)
        return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_started).count();
    const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
    const double eta = rate > 0.0 ? (total - done) / rate : -1.0;
    const int percent = static_cast<int>(done * 100 / total);
    if (m_terminal) {
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(done * kWidth / total);
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar += std::string(static_cast<std::size_t>(kWidth - filled), '.');
        printErr(format("\r[%s] %lld/%lld runs %3d%%  %.1f runs/s  ETA %s\033[K", bar.c_str(),
                        static_cast<long long>(done), static_cast<long long>(total), percent, rate,
                        done >= total ? "0s" : durationText(eta).c_str()));
        m_drawn = true;
        return;
    }
    const int decile = static_cast<int>(done * 10 / total);
    if (decile > m_decile) {
        m_decile = decile;
        printErr(format("%s: %d%% (%lld/%lld runs, %s elapsed, ETA %s)\n", m_prefix.c_str(), decile * 10,
                        static_cast<long long>(done), static_cast<long long>(total), durationText(elapsed).c_str(),
                        done >= total ? "0s" : durationText(eta).c_str()));
    }
}

void ProgressReporter::finish()
{
    if (m_drawn)
        printErr("\n");
    m_drawn = false;
}

} // namespace msts::cli
