#pragma once
// The scenario as the core uses it: every field of FORMATS.md, resolved (defaults filled in).
// Units as in the file (degrees for angles); the core converts to radians where it computes.
// Equality is field by field and exact (one ulp is a difference), with no tolerance: the app uses
// it to tell whether an edit changed anything, the tests to check a save/load round trip.
#include "model/Airspace.h"
#include "model/Geometry.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace msts {

struct Transmitter {
    std::string name;
    Vec2 positionM = Vec2::Zero();
    Vec2 velocityMps = Vec2::Zero(); // zero: ground based
    double avgPowerW = 15.0;
    double carrierHz = 10e9;
    double gainDb = 40.0;
    int pulses = 31;
    double ippS = 0.001;
    double pulseAlphaPerS = 1e5;
    double lossesDb = 0.0;

    double wavelengthM() const { return kSpeedOfLightMps / carrierHz; }
    bool isMoving() const { return velocityMps.squaredNorm() > 0.0; }

    bool operator==(const Transmitter &) const = default;
};

struct Receiver {
    std::string name;
    Vec2 positionM = Vec2::Zero();
    double headingDeg = 0.0;
    double speedMps = 113.13708498984761; // 80 sqrt(2), the paper's
    double maxTurnDegPerStep = 20.0;
    double gainDb = 30.0;
    double noiseFigureDb = 5.0;
    bool mobile = true;

    bool operator==(const Receiver &) const = default;
};

enum class InitialEstimateKind { Truth, Perturbed, Explicit };

struct InitialEstimate {
    InitialEstimateKind kind = InitialEstimateKind::Truth;
    Vec4 value = Vec4::Zero(); // only for Explicit

    bool operator==(const InitialEstimate &) const = default;
};

// A scheduled manoeuvre of a target's truth (MODEL.md 11.3): over (start, start + duration] it
// turns at a constant rate and/or accelerates along its track; the filter knows nothing of it.
struct Manoeuvre {
    double startS = 0.0;
    double durationS = 1.0;
    double turnRateDegPerS = 0.0; // counter-clockwise positive
    double accelMps2 = 0.0;       // along the track

    bool operator==(const Manoeuvre &) const = default;
};

struct Target {
    std::string name;
    Vec2 positionM = Vec2::Zero();
    double speedMps = 100.0;
    double headingDeg = 85.0;
    double rcsM2 = 100.0;
    Vec4 processNoise{50.0, 50.0, 3.0, 3.0}; // diagonal of the truth's Q, per step
    double weight = 1.0;
    std::optional<InitialEstimate> initialEstimate; // wins over filter.initial_estimate
    std::vector<Manoeuvre> manoeuvres;              // in time order, not overlapping

    Vec4 initialState() const
    {
        const Vec2 v = speedMps * unitVector(degToRad(headingDeg));
        return {positionM.x(), positionM.y(), v.x(), v.y()};
    }

    bool operator==(const Target &) const = default;
};

struct TimeConfig {
    double stepS = 1.0;
    double durationS = 1500.0;
    int steps() const { return static_cast<int>(std::llround(durationS / stepS)); }
    double timeAt(int k) const { return k * stepS; } // multiplied, never accumulated

    bool operator==(const TimeConfig &) const = default;
};

enum class MeasurementKind { Delay, Tdoa };

struct MeasurementConfig {
    MeasurementKind kind = MeasurementKind::Delay;
    bool noise = true;
    double floorDelayS = 0.0;
    double floorDopplerHz = 0.0;

    bool operator==(const MeasurementConfig &) const = default;
};

struct FilterConfig {
    Vec4 processNoise{50.0, 50.0, 3.0, 3.0};
    Vec4 initialCovariance{1.0, 1.0, 1.0, 1.0};
    InitialEstimate initialEstimate;

    bool operator==(const FilterConfig &) const = default;
};

enum class SolverKind { Grid, QuasiNewton, Auto };

struct PolicyConfig {
    std::string name = "mia";
    Vec4 ecmWeights{1.0, 1.0, 1.0, 1.0};
    SolverKind solver = SolverKind::Auto;
    int gridPoints = 41;
    int miaSamples = 0; // 0: "auto" = max(10, 4M + 2)
    double standoffM = 0.0;
    int horizonSteps = 1;

    int resolvedMiaSamples(int transmitterCount) const
    {
        return miaSamples > 0 ? miaSamples : std::max(10, 4 * transmitterCount + 2);
    }

    bool operator==(const PolicyConfig &) const = default;
};

struct Scenario {
    std::string name;
    std::string description;
    std::uint64_t seed = 1;
    TimeConfig time;
    double noiseTemperatureK = 290.0;
    MeasurementConfig measurement;
    std::vector<Transmitter> transmitters;
    std::vector<Receiver> receivers;
    std::vector<Target> targets;
    Airspace airspace; // MODEL.md 11: no zones, no separation by default
    FilterConfig filter;
    PolicyConfig policy;
    double divergenceM = 5000.0;

    int mobileReceiverCount() const
    {
        int n = 0;
        for (const Receiver &r : receivers)
            n += r.mobile ? 1 : 0;
        return n;
    }
    // The solver `auto` resolves to: the grid up to 2 mobile receivers, quasi-Newton above.
    SolverKind resolvedSolver() const
    {
        if (policy.solver != SolverKind::Auto)
            return policy.solver;
        return mobileReceiverCount() <= 2 ? SolverKind::Grid : SolverKind::QuasiNewton;
    }

    bool operator==(const Scenario &) const = default;
};

} // namespace msts
