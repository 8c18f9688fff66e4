#pragma once
// The scenario file's vocabulary: its format and version, the limits of its values, the keys of
// each of its objects in the order of FORMATS.md (the reader rejects others, the writer follows
// it), and the ranges the reader checks values against.
#include "scenario/JsonScanner.h"
#include "scenario/JsonText.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

namespace msts::scenariofile {

inline constexpr std::string_view kFormat = "msts-scenario";
inline constexpr int kVersion = 1;
inline constexpr double kPositionLimitM = 1e7;
inline constexpr double kMaxSteps = 1e6;
inline constexpr double kMaxGridEvaluations = 1e7;


inline constexpr std::array<std::string_view, 14> kTopKeys{
    "format",      "version",      "name",      "description", "seed",
    "time",        "environment",  "measurement", "transmitters", "receivers",
    "targets",     "filter",       "policy",    "metrics"};
inline constexpr std::array<std::string_view, 2> kTimeKeys{"step_s", "duration_s"};
inline constexpr std::array<std::string_view, 1> kEnvironmentKeys{"noise_temperature_k"};
inline constexpr std::array<std::string_view, 4> kMeasurementKeys{"kind", "noise", "floor_delay_s",
                                                           "floor_doppler_hz"};
inline constexpr std::array<std::string_view, 10> kTransmitterKeys{
    "name",  "position_m", "velocity_mps", "avg_power_w",       "carrier_hz",
    "gain_db", "pulses",   "ipp_s",        "pulse_alpha_per_s", "losses_db"};
inline constexpr std::array<std::string_view, 8> kReceiverKeys{
    "name",    "position_m", "heading_deg",     "speed_mps", "max_turn_deg_per_step",
    "gain_db", "noise_figure_db", "mobile"};
inline constexpr std::array<std::string_view, 8> kTargetKeys{
    "name",   "position_m",    "speed_mps", "heading_deg",
    "rcs_m2", "process_noise", "weight",    "initial_estimate"};
inline constexpr std::array<std::string_view, 3> kFilterKeys{"process_noise", "initial_covariance",
                                                      "initial_estimate"};
inline constexpr std::array<std::string_view, 7> kPolicyKeys{"name",        "ecm_weights", "solver",
                                                      "grid_points", "mia_samples", "standoff_m",
                                                      "horizon_steps"};
inline constexpr std::array<std::string_view, 1> kMetricsKeys{"divergence_m"};

// The key order of an object, chosen by the key it sits under (array elements: the array's key).
inline KeyList keyOrderFor(std::string_view parentKey)
{
    if (parentKey.empty())
        return kTopKeys;
    if (parentKey == "time")
        return kTimeKeys;
    if (parentKey == "environment")
        return kEnvironmentKeys;
    if (parentKey == "measurement")
        return kMeasurementKeys;
    if (parentKey == "transmitters")
        return kTransmitterKeys;
    if (parentKey == "receivers")
        return kReceiverKeys;
    if (parentKey == "targets")
        return kTargetKeys;
    if (parentKey == "filter")
        return kFilterKeys;
    if (parentKey == "policy")
        return kPolicyKeys;
    if (parentKey == "metrics")
        return kMetricsKeys;
    return {};
}

// A range of numbers, as messages write it: "in (0, 1000]", ">= 0".
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool loOpen = false;
    bool hiOpen = false;

    bool contains(double v) const
    {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
    bool bounded() const { return std::isfinite(lo) || std::isfinite(hi); }
    std::string text() const
    {
        const bool hasLo = std::isfinite(lo);
        const bool hasHi = std::isfinite(hi);
        if (hasLo && hasHi)
            return std::string("in ") + (loOpen ? "(" : "[") + shortestNumber(lo) + ", " + shortestNumber(hi) +
                   (hiOpen ? ")" : "]");
        if (hasLo)
            return std::string(loOpen ? "> " : ">= ") + shortestNumber(lo);
        if (hasHi)
            return std::string(hiOpen ? "< " : "<= ") + shortestNumber(hi);
        return "any number";
    }
};

inline Range anyNumber() { return {}; }
inline Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
inline Range greaterThan(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
inline Range closed(double lo, double hi) { return {lo, hi, false, false}; }
inline Range openClosed(double lo, double hi) { return {lo, hi, true, false}; }

} // namespace msts::scenariofile
