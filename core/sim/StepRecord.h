#pragma once
// What one simulation step produced: the rows of tracks.csv, platforms.csv, measurements.csv and
// decisions.csv (FORMATS.md) before formatting. Step 0 has tracks and platforms only.
#include "policy/HeadingPolicy.h"

#include <optional>
#include <vector>

namespace msts {

struct TrackRecord {
    Vec4 truth = Vec4::Zero();
    Vec4 estimate = Vec4::Zero(); // x_k|k
    Mat4 covariance = Mat4::Identity(); // P_k|k
    double positionErrorM = 0.0;
    double velocityErrorMps = 0.0;
    double nees = 0.0;
    double pcrlbPositionM = 0.0;
    double pcrlbVelocityMps = 0.0; // sqrt([J^-1]_22 + [J^-1]_33); not in tracks.csv
};

// The divergence test of MODEL.md sec. 9: a position error above the threshold, or one that is not
// finite (a NaN compares false with everything, so the test is written as "not within").
inline bool trackLost(double positionErrorM, double divergenceM) { return !(positionErrorM <= divergenceM); }

struct PlatformRecord {
    Vec2 positionM = Vec2::Zero();
    Vec2 velocityMps = Vec2::Zero();
    std::optional<double> headingDeg; // empty for a transmitter that stands still
};

// One (target, transmitter, receiver) channel's measurement; values in the file's units.
struct MeasurementRecord {
    bool ok = false; // false: excluded (MODEL.md sec. 4), the values are meaningless
    double delayS = 0.0;
    double dopplerHz = 0.0;
    double sigmaDelayS = 0.0;
    double sigmaDopplerHz = 0.0;
    double snrDb = 0.0;
};

struct StepRecord {
    int step = 0;
    double timeS = 0.0;
    std::vector<TrackRecord> tracks;           // per target
    std::vector<PlatformRecord> platforms;     // transmitters, then receivers
    std::vector<MeasurementRecord> measurements; // target-major, then transmitter, then receiver
    CostKind costKind = CostKind::None;
    double cost = 0.0;       // meaningful unless costKind is None; may be non-finite (an empty cell)
    double computeUs = 0.0;  // the policy's own compute time
    int constraintFallbacks = 0; // mobile receivers whose step had no feasible heading (MODEL.md 11.2)
    // A receding-horizon policy's plan made at this step: per look-ahead step k + h, every
    // receiver's planned position (MODEL.md 7.7); empty for a greedy policy.
    std::vector<std::vector<Vec2>> plannedPositionsM;
};

} // namespace msts
