#pragma once
// Progress of a long command on stderr: a bar redrawn in place on a terminal, else (batch logs)
// a line at every 10%.
#include <chrono>
#include <cstdint>
#include <string>

namespace msts::cli {

class ProgressReporter {
public:
    // prefix: the command, "msts montecarlo", at the start of every line.
    explicit ProgressReporter(std::string prefix);

    void update(std::int64_t done, std::int64_t total);
    // Ends the bar's line.
    void finish();

private:
    std::string m_prefix;
    bool m_terminal;
    std::chrono::steady_clock::time_point m_started;
    bool m_drawn = false;
    int m_decile = 0;
};

// "42s", "3m05s", "2h10m"; "?" when unknown.
std::string durationText(double seconds);

} // namespace msts::cli
