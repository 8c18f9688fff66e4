#include "sim/InformationMap.h"

#include "filter/Ekf.h"
#include "policy/PolicyContext.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace msts {

InformationMap informationMap(const Scenario &scenario, const StepRecord &record, const InformationMapSpec &spec)
{
    InformationMap map;
    const int M = static_cast<int>(scenario.transmitters.size());
    const int N = static_cast<int>(scenario.receivers.size());
    if (spec.receiver < 0 || spec.receiver >= N || spec.cells < 1 || record.tracks.size() != scenario.targets.size() ||
        record.platforms.size() != static_cast<std::size_t>(M + N) || record.tracks.empty())
        return map;

    // The receivers at step k as the record has them: the policy's view of step k + 1.
    std::vector<ReceiverKinematics> receivers = initialReceivers(scenario);
    for (int i = 0; i < N; ++i) {
        const PlatformRecord &p = record.platforms[static_cast<std::size_t>(M + i)];
        receivers[i].positionM = p.positionM;
        receivers[i].velocityMps = p.velocityMps;
        receivers[i].speedMps = p.velocityMps.norm();
        receivers[i].mobile = receivers[i].mobile && receivers[i].speedMps > 0.0; // the fixed policy's stand still
        if (p.headingDeg)
            receivers[i].headingRad = degToRad(*p.headingDeg);
    }
    const Mat4 A = transitionMatrix(scenario.time.stepS);
    const Mat4 Q = scenario.filter.processNoise.asDiagonal();
    std::vector<TargetPrediction> predictions;
    for (const TrackRecord &track : record.tracks)
        predictions.push_back({A * track.estimate, A * track.covariance * A.transpose() + Q});
    PolicyContext context =
        makePolicyContext(scenario, record.step + 1, receivers, predictions, channelRadars(scenario));

    // Every target's information without the moved receiver: the prior and the others flying straight.
    const int moved = spec.receiver;
    std::vector<Mat4> others;
    for (int t = 0; t < context.targetCount(); ++t) {
        Mat4 j = context.targets[t].information;
        for (int i = 0; i < N; ++i)
            if (i != moved)
                context.addReceiverInformation(t, i, unitVector(context.receivers[i].headingRad), j);
        others.push_back(j);
    }

    map.cells = spec.cells;
    map.cellM = 2.0 * spec.halfWidthM / spec.cells;
    map.firstCellM = spec.centreM - Vec2::Constant(spec.halfWidthM - 0.5 * map.cellM);
    map.values.resize(static_cast<std::size_t>(spec.cells) * spec.cells);
    const ReceiverKinematics start = context.receivers[moved];
    const Vec2 headingUnit = unitVector(start.headingRad);
    // PolicyContext moves the receiver one step along its heading: start it one step before the cell.
    const Vec2 oneStep = start.mobile ? Vec2(context.stepS * start.speedMps * headingUnit) : Vec2::Zero();
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (int row = 0; row < spec.cells; ++row)
        for (int column = 0; column < spec.cells; ++column) {
            context.receivers[moved].positionM = map.cellCentreM(column, row) - oneStep;
            double value = 0.0;
            for (int t = 0; t < context.targetCount(); ++t) {
                Mat4 j = others[t];
                context.addReceiverInformation(t, moved, headingUnit, j);
                value += context.targets[t].weight * std::log(j.determinant());
            }
            map.values[static_cast<std::size_t>(row) * spec.cells + column] = value;
            if (std::isfinite(value)) {
                lo = std::min(lo, value);
                hi = std::max(hi, value);
            }
        }
    map.minValue = std::isfinite(lo) ? lo : 0.0;
    map.maxValue = std::isfinite(hi) ? hi : 0.0;
    return map;
}

InformationMapSpec defaultInformationMapSpec(const StepRecord &record, int receiver, int cells)
{
    InformationMapSpec spec;
    spec.receiver = receiver;
    spec.cells = cells;
    if (record.tracks.empty())
        return spec;
    spec.centreM = positionOf(record.tracks.front().estimate);
    double farthest = 0.0;
    for (const PlatformRecord &p : record.platforms)
        farthest = std::max(farthest, (p.positionM - spec.centreM).norm());
    spec.halfWidthM = std::clamp(1.2 * farthest, 5000.0, 300000.0);
    if (!std::isfinite(spec.halfWidthM))
        spec.halfWidthM = 20000.0;
    return spec;
}

} // namespace msts
