// PolicyContext's constraints (MODEL.md 7.6 and 11.2, docs/model.md 7.6 and 7.8): which headings
// of a receiver's turn box keep the standoff, stay clear of the zones with a way out, and keep
// the separation, as a predicate and as intervals.
#include "model/ZoneGeometry.h"
#include "policy/PolicyContext.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msts {
namespace {

constexpr int kScanSamples = 181;        // headings scanned across the turn box for the zones
constexpr int kBisections = 30;          // per boundary: to 1e-9 of the box
constexpr double kDiscToleranceM = 1e-6; // a turn circle touching a zone is clear (rounding)

double tightestTurnRadius(const ReceiverKinematics &r, double stepS)
{
    const double half = 0.5 * std::min(r.maxTurnRad, kPi);
    return stepS * r.speedMps / (2.0 * std::sin(half));
}

bool discClear(const NearbyZones &near, const TurnCircle &disc)
{
    for (const Zone *zone : near.noFly)
        if (signedDistance(*zone, disc.centreM) < disc.radiusM - kDiscToleranceM)
            return false;
    return !near.keepIn || signedDistance(*near.keepIn, disc.centreM) <= -(disc.radiusM - kDiscToleranceM);
}

// box minus the forbidden intervals, sorted.
std::vector<HeadingInterval> subtract(std::vector<HeadingInterval> feasible,
                                      const std::vector<HeadingInterval> &forbidden)
{
    for (const HeadingInterval &f : forbidden) {
        std::vector<HeadingInterval> next;
        for (const HeadingInterval &a : feasible) {
            if (f.hiRad <= a.loRad || f.loRad >= a.hiRad) {
                next.push_back(a);
                continue;
            }
            if (f.loRad > a.loRad)
                next.push_back({a.loRad, f.loRad});
            if (f.hiRad < a.hiRad)
                next.push_back({f.hiRad, a.hiRad});
        }
        feasible.swap(next);
    }
    std::sort(feasible.begin(), feasible.end(),
              [](const HeadingInterval &a, const HeadingInterval &b) { return a.loRad < b.loRad; });
    return feasible;
}

} // namespace

NearbyZones PolicyContext::zonesNear(int receiver) const
{
    NearbyZones near;
    const ReceiverKinematics &r = receivers[receiver];
    if (!hasZones() || !r.mobile)
        return near;
    const double reach = stepS * r.speedMps + 2.0 * tightestTurnRadius(r, stepS) + 1.0;
    for (const Zone &zone : airspace->noFly) {
        const BoundingDisc disc = boundingDisc(zone);
        if ((r.positionM - disc.centreM).norm() - disc.radiusM < reach && signedDistance(zone, r.positionM) < reach)
            near.noFly.push_back(&zone);
    }
    if (airspace->keepIn && signedDistance(*airspace->keepIn, r.positionM) > -reach)
        near.keepIn = &*airspace->keepIn;
    return near;
}

bool PolicyContext::stepClearOfZones(int receiver, double headingRad, const NearbyZones &near) const
{
    const ReceiverKinematics &r = receivers[receiver];
    if (!r.mobile || near.empty())
        return true;
    const double length = stepS * r.speedMps;
    const Vec2 end = r.positionM + length * unitVector(headingRad);
    for (const Zone *zone : near.noFly)
        if (segmentEnters(*zone, r.positionM, end))
            return false;
    if (near.keepIn && !segmentStaysInside(*near.keepIn, r.positionM, end))
        return false;
    for (const int side : {+1, -1})
        if (discClear(near, tightestTurnCircle(end, headingRad, length, r.maxTurnRad, side)))
            return true;
    return false;
}

bool PolicyContext::headingFeasible(int receiver, double headingRad) const
{
    return keepsStandoff(receiver, headingRad) &&
           (!hasZones() || stepClearOfZones(receiver, headingRad, zonesNear(receiver)));
}

double PolicyContext::constraintMargin(int receiver, double headingRad, double *dMargin, const NearbyZones *near) const
{
    double margin = std::numeric_limits<double>::infinity();
    double derivative = 0.0;
    if (standoffM > 0.0)
        margin = standoffMargin(receiver, headingRad, &derivative);
    const ReceiverKinematics &r = receivers[receiver];
    if (hasZones() && r.mobile) {
        const NearbyZones own = near ? NearbyZones{} : zonesNear(receiver);
        const NearbyZones &zones = near ? *near : own;
        const double length = stepS * r.speedMps;
        const Vec2 end = r.positionM + length * unitVector(headingRad);
        const Vec2 dEnd = length * Vec2(-std::sin(headingRad), std::cos(headingRad));
        const auto consider = [&](const Zone &zone, double sign) {
            Vec2 gradient;
            const double m = sign * signedDistance(zone, end, &gradient);
            if (m < margin) {
                margin = m;
                derivative = sign * gradient.dot(dEnd);
            }
        };
        for (const Zone *zone : zones.noFly)
            consider(*zone, 1.0);
        if (zones.keepIn)
            consider(*zones.keepIn, -1.0);
    }
    if (dMargin)
        *dMargin = derivative;
    return margin;
}

bool PolicyContext::headingsNear(int receiver, const Vec2 &point, double distance, std::vector<HeadingInterval> &near,
                                 bool &all) const
{
    // |r0 + s u(theta) - p| < d  <=>  cos(theta - phi) > kappa, phi the bearing of p from r0,
    // kappa = (D^2 + s^2 - d^2) / (2 s D).
    const ReceiverKinematics &r = receivers[receiver];
    const double s = stepS * r.speedMps;
    const Vec2 toPoint = point - r.positionM;
    const double D = toPoint.norm();
    all = false;
    if (D <= 0.0 || s <= 0.0) {
        all = D < distance;
        return all;
    }
    const double kappa = (D * D + s * s - distance * distance) / (2.0 * s * D);
    if (kappa >= 1.0)
        return false; // no heading comes that close
    if (kappa < -1.0) {
        all = true; // every heading does
        return true;
    }
    const double halfWidth = std::acos(kappa);
    const double bearing = std::atan2(toPoint.y(), toPoint.x());
    // Bring the arc's centre near the box centre; it may appear twice around.
    const double centre = r.headingRad + wrapAngle(bearing - r.headingRad);
    for (double shift : {-2.0 * kPi, 0.0, 2.0 * kPi})
        near.push_back({centre + shift - halfWidth, centre + shift + halfWidth});
    return true;
}

template <typename Holds>
std::vector<HeadingInterval> PolicyContext::scanIntervals(const std::vector<HeadingInterval> &within, double spacingRad,
                                                          Holds holds) const
{
    std::vector<HeadingInterval> result;
    for (const HeadingInterval &box : within) {
        const auto boundary = [&](double outside, double inside) { // the feasible end of the change
            for (int it = 0; it < kBisections; ++it) {
                const double middle = 0.5 * (outside + inside);
                (holds(middle) ? inside : outside) = middle;
            }
            return inside;
        };
        // Samples spacingRad apart (the whole turn box gets kScanSamples), at least 3.
        const int samples = std::max(3, static_cast<int>(std::ceil((box.hiRad - box.loRad) / spacingRad)) + 1);
        double previousHeading = box.loRad;
        bool previousHolds = false;
        double start = 0.0;
        for (int s = 0; s < samples; ++s) {
            const double h = s == samples - 1 ? box.hiRad : box.loRad + (box.hiRad - box.loRad) * s / (samples - 1);
            const bool ok = holds(h);
            if (ok && !previousHolds)
                start = s == 0 ? h : boundary(previousHeading, h);
            if (!ok && previousHolds)
                result.push_back({start, boundary(h, previousHeading)});
            previousHeading = h;
            previousHolds = ok;
        }
        if (previousHolds)
            result.push_back({start, box.hiRad});
    }
    return result;
}

std::vector<HeadingInterval> PolicyContext::feasibleIntervals(int receiver, std::span<const Vec2> separatedFrom) const
{
    const HeadingInterval box = turnBox(receiver);
    const bool separation = minSeparationM() > 0.0 && !separatedFrom.empty();
    if (!receivers[receiver].mobile || (!constrained() && !separation))
        return {box};
    std::vector<HeadingInterval> forbidden;
    bool all = false;
    if (standoffM > 0.0)
        for (const PredictedTarget &t : targets)
            if (headingsNear(receiver, positionOf(t.x), standoffM, forbidden, all) && all)
                return {};
    if (separation)
        for (const Vec2 &other : separatedFrom)
            if (headingsNear(receiver, other, minSeparationM(), forbidden, all) && all)
                return {};
    std::vector<HeadingInterval> feasible = subtract({box}, forbidden);
    const double spacing = std::max(1e-12, (box.hiRad - box.loRad) / (kScanSamples - 1));

    const NearbyZones near = zonesNear(receiver);
    if (!near.empty() && !feasible.empty())
        feasible = scanIntervals(feasible, spacing, [&](double h) { return stepClearOfZones(receiver, h, near); });

    return feasible;
}

bool PolicyContext::separated(const std::vector<double> &headingsRad) const
{
    const double s = minSeparationM();
    if (s <= 0.0)
        return true;
    std::vector<Vec2> ends;
    for (int i = 0; i < receiverCount(); ++i)
        if (receivers[i].mobile)
            ends.push_back(receiverAt(i, headingsRad[i]).positionM);
    for (std::size_t i = 0; i < ends.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if ((ends[i] - ends[j]).norm() < s)
                return false;
    return true;
}

} // namespace msts
