// PolicyContext's constraints (MODEL.md 7.6 and 11.2, docs/model.md 7.6 and 7.8): which headings
// of a receiver's turn box keep the standoff and stay clear of the zones with a way out, and the
// feasible intervals with the separation (whose pairwise test is PolicySeparation.cpp's).
#include "model/ZoneGeometry.h"
#include "policy/EscapeTurns.h"
#include "policy/PolicyContext.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msts {

using escape::closestApproachS;
using escape::escapeTurns;
using escape::separationThreatens;

namespace {

constexpr int kScanSamples = 181;        // headings scanned across the turn box for the zones
constexpr int kEscapeScanSamples = 37;   // for the standoff's escape alone: it forbids one arc or two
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

// How far ahead an escape is checked, in steps: twice the time to turn all the way round. A
// certificate for ever would be stricter than needed (the receiver can turn again later) and
// would count targets far away that outrun it.
int escapeHorizon(const ReceiverKinematics &r) { return 2 * escapeTurns(r) + 2; }

// Whether a target can matter to the standoff escape of a receiver at `from`, `steps` steps
// before the escape starts (0 at the step's end, 1 at its start: then within one step more). Not
// when the receiver outruns it whatever heading of its turn grid it holds (V cos(C/2) > |v_t|)
// and is so far that it could first turn all the way round: somewhere on that turn it heads away
// with the gap opening, and flying straight on from there keeps d_min plus `spreads` of the
// target's predicted position spread at the horizon. threatReach: the part that does not depend
// on `from`.
ThreatReach threatReach(const PredictedTarget &target, const ReceiverKinematics &r, double standoffM, double spreads,
                        int steps, double stepS)
{
    const double targetSpeed = velocityOf(target.x).norm();
    const double outrun = r.speedMps * std::cos(0.5 * std::min(r.maxTurnRad, kPi));
    const double radius = standoffM + steps * stepS * r.speedMps +
                          spreads * target.positionSpreadM((escapeHorizon(r) + 1 + steps) * stepS);
    const double reach = (escapeTurns(r) + 2) * stepS * (r.speedMps + targetSpeed);
    return {outrun <= targetSpeed, radius + reach};
}

bool threatens(const PredictedTarget &target, const ReceiverKinematics &r, const Vec2 &from, double standoffM,
               double spreads, int steps, double stepS)
{
    const ThreatReach threat = threatReach(target, r, standoffM, spreads, steps, stepS);
    return threat.always || (from - positionOf(target.x)).norm() <= threat.limitM;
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

std::vector<PolicyContext::EscapeThreat> PolicyContext::escapeThreats(int receiver, double spreads) const
{
    std::vector<EscapeThreat> threats;
    for (const PredictedTarget &t : targets)
        threats.push_back({&t, threatReach(t, receivers[receiver], standoffM, spreads, 0, stepS)});
    return threats;
}

bool PolicyContext::standoffEscapes(int receiver, double headingRad, double spreads) const
{
    return standoffEscapes(receiver, headingRad, spreads, escapeThreats(receiver, spreads));
}

bool PolicyContext::standoffEscapes(int receiver, double headingRad, double spreads,
                                    std::span<const EscapeThreat> candidates) const
{
    const ReceiverKinematics &r = receivers[receiver];
    if (standoffM <= 0.0 || !r.mobile)
        return true;
    const double length = stepS * r.speedMps;
    const Vec2 along = unitVector(headingRad);
    const Vec2 end = r.positionM + length * along;
    const int horizon = escapeHorizon(r);
    thread_local std::vector<const PredictedTarget *> threats; // no allocation per heading scanned
    threats.clear();
    for (const EscapeThreat &c : candidates)
        if (c.reach.always || (end - positionOf(c.target->x)).norm() <= c.reach.limitM)
            threats.push_back(c.target);
    if (threats.empty())
        return true;
    // The radius to keep from target t at step k + h (h >= 1 beyond the step; h need not be
    // whole), and where it is.
    const auto radius = [&](const PredictedTarget &t, double h) {
        return standoffM - kBoundaryToleranceM +
               (spreads > 0.0 && h >= 1.0 ? spreads * t.positionSpreadM(h * stepS) : 0.0);
    };
    const auto predictedAt = [&](const PredictedTarget &t, int h) {
        return Vec2(positionOf(t.x) + h * stepS * velocityOf(t.x));
    };
    // The leg from `position` at step k + h to `next` at k + h + 1 keeps every radius.
    const auto legKeeps = [&](const Vec2 &position, const Vec2 &next, int h) {
        for (const PredictedTarget *t : threats)
            if (segmentDistance(Vec2::Zero(), position - predictedAt(*t, h), next - predictedAt(*t, h + 1)) <
                radius(*t, h))
                return false;
        return true;
    };
    // Flying straight on at `velocity` from `position` (at step k + h, h >= 1) to the horizon keeps
    // every radius: the relative motion is a straight line, closest where it stops closing or at
    // the horizon; the radius is taken at that time.
    const auto foreverKeeps = [&](const Vec2 &position, const Vec2 &velocity, int h) {
        for (const PredictedTarget *t : threats) {
            const Vec2 offset = position - predictedAt(*t, h);
            const Vec2 relative = velocity - velocityOf(t->x);
            const double closestS = closestApproachS(offset, relative);
            const double keep = radius(*t, std::min<double>(h + closestS / stepS, horizon));
            const double closest2 = (offset + closestS * relative).squaredNorm();
            if (closest2 < keep * keep)
                return false;
        }
        return true;
    };
    const auto straightOnKeeps = [&](const Vec2 &position, const Vec2 &direction, int h) {
        const Vec2 velocity = r.speedMps * direction;
        if (h >= 1)
            return foreverKeeps(position, velocity, h);
        const Vec2 next = position + stepS * velocity; // the leg to k + 1 at d_min only
        return legKeeps(position, next, 0) && foreverKeeps(next, velocity, 1);
    };
    const int turns = escapeTurns(r);
    const double turn = std::min(r.maxTurnRad, kPi);
    const double turnCos = std::cos(turn);
    const double turnSin = std::sin(turn);
    for (const int side : {+1, -1}) {
        Vec2 position = end;
        Vec2 direction = along; // turned by side x C a step, by rotation
        for (int h = 0;; ++h) {
            if (straightOnKeeps(position, direction, h))
                return true;
            if (h == turns)
                break;
            direction = Vec2(turnCos * direction.x() - side * turnSin * direction.y(),
                             side * turnSin * direction.x() + turnCos * direction.y());
            const Vec2 next = position + length * direction;
            if (!legKeeps(position, next, h))
                break;
            position = next;
        }
    }
    return false;
}

void PolicyContext::chooseStandoffMargins()
{
    standoffSpread.assign(receivers.size(), 0.0);
    if (standoffM <= 0.0)
        return;
    // A level holds when one heading of a coarse grid over the box keeps it (most steps: the
    // first one tried); the policies then scan the box finely at that level.
    constexpr int kLevelSamples = 37;
    for (int i = 0; i < receiverCount(); ++i) {
        if (!receivers[i].mobile)
            continue;
        // No target within reach of the escape even at the widest margin: every level holds.
        if (std::none_of(targets.begin(), targets.end(), [&](const PredictedTarget &t) {
                return threatens(t, receivers[i], receivers[i].positionM, standoffM, 3.0, 1, stepS);
            })) {
            standoffSpread[i] = 3.0;
            continue;
        }
        const HeadingInterval box = turnBox(i);
        const NearbyZones near = zonesNear(i);
        for (const double spreads : {3.0, 2.0, 1.0}) {
            const std::vector<EscapeThreat> threats = escapeThreats(i, spreads);
            bool holds = false;
            for (int s = 0; s < kLevelSamples && !holds; ++s) {
                // From the middle outwards: the previous heading first.
                const int offset = (s + 1) / 2 * (s % 2 ? 1 : -1);
                const double h = 0.5 * (box.loRad + box.hiRad) + offset * (box.hiRad - box.loRad) / (kLevelSamples - 1);
                holds = standoffMargin(i, h) >= -kBoundaryToleranceM && standoffEscapes(i, h, spreads, threats) &&
                        stepClearOfZones(i, h, near);
            }
            if (holds) {
                standoffSpread[i] = spreads;
                break;
            }
        }
    }
}

bool PolicyContext::headingFeasible(int receiver, double headingRad, bool exact) const
{
    return keepsStandoff(receiver, headingRad, exact) &&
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

PolicyContext::ReceiverFeasibility
PolicyContext::receiverFeasibility(int receiver, std::span<const ReceiverKinematics> separatedFrom,
                                   const SeparationRoom *room) const
{
    const bool leaveRoom = room != nullptr;
    ReceiverFeasibility f;
    const HeadingInterval box = turnBox(receiver);
    const bool separation = minSeparationM() > 0.0 && (!separatedFrom.empty() || leaveRoom);
    if (!receivers[receiver].mobile || (!constrained() && !separation)) {
        f.closedForm = {box};
        return f;
    }
    std::vector<HeadingInterval> forbidden;
    bool all = false;
    if (standoffM > 0.0)
        for (const PredictedTarget &t : targets)
            if (headingsNear(receiver, positionOf(t.x), standoffM, forbidden, all) && all)
                return f;
    if (separation)
        for (const ReceiverKinematics &other : separatedFrom)
            if (headingsNear(receiver, other.positionM, minSeparationM(), forbidden, all) && all)
                return f;
    f.closedForm = subtract({box}, forbidden);

    NearbyZones near = zonesNear(receiver);
    f.spacingRad = std::max(1e-12, (box.hiRad - box.loRad) / ((near.empty() ? kEscapeScanSamples : kScanSamples) - 1));
    const ReceiverKinematics &r = receivers[receiver];
    const double spread = spreadFor(receiver);
    const bool escapes = standoffM > 0.0 && std::any_of(targets.begin(), targets.end(), [&](const PredictedTarget &t) {
                             return threatens(t, r, r.positionM, standoffM, spread, 1, stepS);
                         });
    std::vector<EscapeThreat> threats = escapes ? escapeThreats(receiver, spread) : std::vector<EscapeThreat>{};
    // The others placed this step that this receiver could meet while it turns its way out.
    std::vector<ReceiverKinematics> neighbours;
    if (separation)
        for (const ReceiverKinematics &other : separatedFrom)
            if (separationThreatens(r, other, minSeparationM(), stepS))
                neighbours.push_back(other);
    // The receivers still to be placed that could meet this one, each with its separationOptions.
    std::vector<std::vector<ReceiverKinematics>> later;
    if (leaveRoom && minSeparationM() > 0.0)
        for (int j = receiver + 1; j < receiverCount(); ++j) {
            const ReceiverKinematics &other = receivers[j];
            const double reach = stepS * (r.speedMps + other.speedMps);
            if (other.mobile && separationThreatens(r, other, minSeparationM() + reach, stepS))
                later.push_back(room->optionsOf(j));
        }
    if (!escapes && near.empty() && neighbours.empty() && later.empty())
        return f;
    f.holds = [this, receiver, spread, escapes, threats = std::move(threats), near = std::move(near),
               neighbours = std::move(neighbours), later = std::move(later)](double h) {
        if (escapes && !standoffEscapes(receiver, h, spread, threats))
            return false;
        if (!stepClearOfZones(receiver, h, near))
            return false;
        if (neighbours.empty() && later.empty())
            return true;
        const ReceiverKinematics moved = receiverAt(receiver, h);
        return std::all_of(neighbours.begin(), neighbours.end(),
                           [&](const ReceiverKinematics &other) { return canSeparate(moved, other); }) &&
               std::all_of(later.begin(), later.end(), [&](const std::vector<ReceiverKinematics> &options) {
                   return std::any_of(options.begin(), options.end(),
                                      [&](const ReceiverKinematics &o) { return canSeparate(moved, o); });
               });
    };
    return f;
}

std::vector<HeadingInterval> PolicyContext::feasibleIntervals(const ReceiverFeasibility &feasibility) const
{
    if (!feasibility.holds || feasibility.closedForm.empty())
        return feasibility.closedForm;
    return scanIntervals(feasibility.closedForm, feasibility.spacingRad, feasibility.holds);
}

std::vector<HeadingInterval>
PolicyContext::feasibleIntervals(int receiver, std::span<const ReceiverKinematics> separatedFrom, bool leaveRoom) const
{
    const SeparationRoom room(*this);
    return feasibleIntervals(receiverFeasibility(receiver, separatedFrom, leaveRoom ? &room : nullptr));
}

} // namespace msts
