#include "policy/PolicyContext.h"

#include "filter/Ekf.h"
#include "radar/RadarEquation.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace msts {

std::vector<ReceiverKinematics> initialReceivers(const Scenario &scenario, bool receiversMove)
{
    std::vector<ReceiverKinematics> receivers;
    for (const Receiver &r : scenario.receivers) {
        ReceiverKinematics k;
        k.positionM = r.positionM;
        k.headingRad = degToRad(r.headingDeg);
        k.speedMps = r.speedMps;
        k.maxTurnRad = degToRad(r.maxTurnDegPerStep);
        k.mobile = r.mobile && receiversMove;
        k.velocityMps = k.mobile ? Vec2(k.speedMps * unitVector(k.headingRad)) : Vec2::Zero();
        receivers.push_back(k);
    }
    return receivers;
}

std::vector<TransmitterKinematics> transmittersAt(const Scenario &scenario, int k)
{
    std::vector<TransmitterKinematics> transmitters;
    for (const Transmitter &tx : scenario.transmitters)
        transmitters.push_back({tx.positionM + scenario.time.timeAt(k) * tx.velocityMps, tx.velocityMps});
    return transmitters;
}

std::vector<ChannelRadar> channelRadars(const Scenario &scenario)
{
    std::vector<ChannelRadar> radar;
    for (const Target &target : scenario.targets)
        for (const Transmitter &tx : scenario.transmitters)
            for (const Receiver &rx : scenario.receivers)
                radar.push_back(makeChannelRadar(tx, rx, target, scenario));
    return radar;
}

PolicyContext makePolicyContext(const Scenario &scenario, int k, std::vector<ReceiverKinematics> receivers,
                                std::span<const TargetPrediction> predictions, std::vector<ChannelRadar> radar,
                                std::shared_ptr<const Airspace> airspace)
{
    PolicyContext context;
    context.stepS = scenario.time.stepS;
    context.receivers = std::move(receivers);
    context.transmitters = transmittersAt(scenario, k);
    for (std::size_t t = 0; t < predictions.size(); ++t) {
        PredictedTarget target;
        target.x = predictions[t].x;
        target.P = predictions[t].P;
        target.information = target.P.ldlt().solve(Mat4::Identity());
        target.weight = scenario.targets[t].weight;
        context.targets.push_back(target);
    }
    context.radar = std::move(radar);
    context.A = transitionMatrix(scenario.time.stepS);
    context.Q = scenario.filter.processNoise.asDiagonal();
    context.ecmWeights = scenario.policy.ecmWeights;
    context.standoffM = scenario.policy.standoffM;
    if (airspace)
        context.airspace = std::move(airspace);
    else if (scenario.airspace != Airspace{})
        context.airspace = std::make_shared<const Airspace>(scenario.airspace);
    context.chooseStandoffMargins();
    return context;
}

double PredictedTarget::positionSpreadM(double afterS) const
{
    // The trace of the position block of A(tau) P A(tau)^T for the NCV A:
    // tr P_pp + 2 tau tr P_pv + tau^2 tr P_vv.
    const double trace = P(0, 0) + P(1, 1) + 2.0 * afterS * (P(0, 2) + P(1, 3)) + afterS * afterS * (P(2, 2) + P(3, 3));
    return std::sqrt(std::max(0.0, trace));
}

std::vector<int> PolicyContext::mobileReceivers() const
{
    std::vector<int> ids;
    for (int i = 0; i < receiverCount(); ++i)
        if (receivers[i].mobile)
            ids.push_back(i);
    return ids;
}

std::vector<double> PolicyContext::previousHeadings() const
{
    std::vector<double> headings;
    headings.reserve(receivers.size());
    for (const ReceiverKinematics &r : receivers)
        headings.push_back(r.headingRad);
    return headings;
}

void PolicyContext::moveAlong(int receiver, const Vec2 &headingUnit, Vec2 &positionM, Vec2 &velocityMps) const
{
    const ReceiverKinematics &previous = receivers[receiver];
    velocityMps = previous.mobile ? Vec2(previous.speedMps * headingUnit) : Vec2::Zero();
    positionM = previous.positionM + stepS * velocityMps; // eq. (15); a fixed receiver stays
}

ReceiverKinematics PolicyContext::receiverAt(int receiver, double headingRad) const
{
    ReceiverKinematics next = receivers[receiver];
    moveAlong(receiver, unitVector(headingRad), next.positionM, next.velocityMps);
    if (next.mobile)
        next.headingRad = headingRad;
    return next;
}

Mat4 PolicyContext::receiverInformation(int target, int receiver, double headingRad, Mat4 *dPhi,
                                        int *usableChannels) const
{
    return receiverInformation(target, receiver, unitVector(headingRad), dPhi, usableChannels);
}

Mat4 PolicyContext::receiverInformation(int target, int receiver, const Vec2 &headingUnit, Mat4 *dPhi,
                                        int *usableChannels) const
{
    Mat4 phi = Mat4::Zero();
    if (!dPhi) {
        const int usable = addReceiverInformation(target, receiver, headingUnit, phi);
        if (usableChannels)
            *usableChannels = usable;
        return phi;
    }
    const ReceiverKinematics &previous = receivers[receiver];
    Vec2 position;
    Vec2 velocity;
    moveAlong(receiver, headingUnit, position, velocity);
    const Vec4 &x = targets[target].x;
    int usable = 0;
    dPhi->setZero();
    for (int j = 0; j < transmitterCount(); ++j) {
        const ChannelGeometry geometry{transmitters[j].positionM, transmitters[j].velocityMps, position, velocity};
        const ChannelRadar &r = channelRadar(target, j, receiver);
        const ChannelEvaluation ch = evaluateChannel(r, x, geometry);
        if (!ch.usable)
            continue;
        ++usable;
        phi += channelInformation(ch);
        if (previous.mobile) {
            // d r/d theta = V dt [-sin, cos], d v/d theta = V [-sin, cos].
            const Vec2 perpendicular = previous.speedMps * Vec2(-headingUnit.y(), headingUnit.x());
            const ChannelSensitivity s = channelSensitivity(r, x, geometry, ch, stepS * perpendicular, perpendicular);
            *dPhi += channelInformationDerivative(ch, s);
        }
    }
    if (usableChannels)
        *usableChannels = usable;
    return phi;
}

int PolicyContext::addReceiverInformation(int target, int receiver, const Vec2 &headingUnit, Mat4 &phi) const
{
    ChannelGeometry geometry;
    moveAlong(receiver, headingUnit, geometry.receiverPositionM, geometry.receiverVelocityMps);
    const Vec4 &x = targets[target].x;
    int usable = 0;
    for (int j = 0; j < transmitterCount(); ++j) {
        geometry.transmitterPositionM = transmitters[j].positionM;
        geometry.transmitterVelocityMps = transmitters[j].velocityMps;
        usable += addChannelInformation(channelRadar(target, j, receiver), x, geometry, phi) ? 1 : 0;
    }
    return usable;
}

HeadingInterval PolicyContext::turnBox(int receiver) const
{
    const ReceiverKinematics &r = receivers[receiver];
    return {r.headingRad - r.maxTurnRad, r.headingRad + r.maxTurnRad};
}

double PolicyContext::standoffMargin(int receiver, double headingRad, double *dMargin) const
{
    const ReceiverKinematics rx = receiverAt(receiver, headingRad);
    const Vec2 dPosition = stepS * rx.speedMps * Vec2(-std::sin(headingRad), std::cos(headingRad));
    double best = std::numeric_limits<double>::infinity();
    double bestDerivative = 0.0;
    for (const PredictedTarget &t : targets) {
        const Vec2 offset = rx.positionM - positionOf(t.x);
        const double d = offset.norm();
        if (d < best) {
            best = d;
            bestDerivative = d > 0.0 ? offset.dot(dPosition) / d : 0.0;
        }
    }
    if (dMargin)
        *dMargin = rx.mobile ? bestDerivative : 0.0;
    return best - standoffM;
}

double PolicyContext::farthestHeading(int receiver, std::span<const ReceiverKinematics> separatedFrom) const
{
    // The margin is smooth and has few extrema over the box: a fine scan, then a golden-section
    // polish around the best sample.
    const NearbyZones near = hasZones() ? zonesNear(receiver) : NearbyZones{};
    const double separation = minSeparationM();
    const auto margin = [&](double h) {
        double m = constraintMargin(receiver, h, nullptr, &near);
        if (separation > 0.0 && !separatedFrom.empty()) {
            const Vec2 end = receiverAt(receiver, h).positionM;
            for (const ReceiverKinematics &other : separatedFrom)
                m = std::min(m, (end - other.positionM).norm() - separation);
        }
        return m;
    };
    const HeadingInterval box = turnBox(receiver);
    constexpr int kSamples = 181;
    double bestHeading = box.loRad;
    double bestMargin = -std::numeric_limits<double>::infinity();
    for (int s = 0; s < kSamples; ++s) {
        const double h = box.loRad + (box.hiRad - box.loRad) * s / (kSamples - 1);
        const double m = margin(h);
        if (m > bestMargin) {
            bestMargin = m;
            bestHeading = h;
        }
    }
    const double step = (box.hiRad - box.loRad) / (kSamples - 1);
    double lo = std::max(box.loRad, bestHeading - step);
    double hi = std::min(box.hiRad, bestHeading + step);
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int it = 0; it < 40; ++it) {
        const double a = hi - g * (hi - lo);
        const double b = lo + g * (hi - lo);
        if (margin(a) >= margin(b))
            hi = b;
        else
            lo = a;
    }
    const double polished = 0.5 * (lo + hi);
    return margin(polished) >= bestMargin ? polished : bestHeading;
}

std::vector<double> PolicyContext::farthestHeadings(const std::vector<int> &free, std::vector<double> headings) const
{
    constexpr int kSweeps = 3;
    constexpr int kSamplesPerArc = 37;
    std::vector<ReceiverKinematics> others;
    for (int sweep = 0; sweep < kSweeps; ++sweep)
        for (const int i : free) {
            if (!receivers[i].mobile || !(receivers[i].maxTurnRad > 0.0))
                continue;
            // A receiver none of whose headings keeps the zones and the standoff keeps its own
            // fallback; the others stay on their feasible arcs (the zones and the standoff come
            // first) and there take the heading farthest from the others' step ends.
            const std::vector<HeadingInterval> arcs = feasibleIntervals(i);
            if (arcs.empty())
                continue;
            others.clear();
            for (int j = 0; j < receiverCount(); ++j)
                if (j != i && receivers[j].mobile)
                    others.push_back(receiverAt(j, headings[j]));
            double bestDistance = -1.0;
            for (const HeadingInterval &arc : arcs)
                for (int s = 0; s < kSamplesPerArc; ++s) {
                    const double h = arc.loRad + (arc.hiRad - arc.loRad) * s / (kSamplesPerArc - 1);
                    const Vec2 end = receiverAt(i, h).positionM;
                    double nearest = std::numeric_limits<double>::infinity();
                    for (const ReceiverKinematics &other : others)
                        nearest = std::min(nearest, (end - other.positionM).norm());
                    if (nearest > bestDistance) {
                        bestDistance = nearest;
                        headings[i] = h;
                    }
                }
        }
    return headings;
}

} // namespace msts
