// Receding-horizon planning (MODEL.md 7.7) against independent derivations: horizonCost's analytic
// gradient against central finite differences of horizonCost itself (without and with the
// constraint penalty); H = 1 against the greedy objectives of PolicyObjectives (ECM's ln J and
// MII's prior form, and their gradients); H = 2, 3 against a covariance recursion and receiver
// motion written out in this file (evaluateChannel + channelInformation, full Eigen inverses); the
// planner's applied headings against the exact feasibility tests of the context.
#include "EcmMiiTestSupport.h"
#include "ZoneTestSupport.h"
#include "policy/RecedingHorizon.h"
#include "radar/DelayDopplerModel.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace msts;
using namespace msts::test;

namespace {

constexpr double kFloorDelayS = 2e-8;
constexpr double kFloorDopplerHz = 0.5;
// The gradient checks: the five-point central difference
//     D(h) = (8 (f(u+h) - f(u-h)) - (f(u+2h) - f(u-2h))) / (12 h),
// extrapolated (16 D(h) - D(2h)) / 15 (truncation O(h^6)), at h = 1e-3 rad (2e-4 rad with the
// penalty, whose second derivative jumps where a margin crosses zero). Its error is then the
// cost's rounding noise sigma times ~1.05 / h; sigma is measured per problem (costNoise; the
// information recursion's inverses make it grow with H and near a target, to ~1e-11 of the cost
// here). A plain central difference at h = 1e-6 would carry 1000 times that noise and hide
// gradient errors of that size.
constexpr double kFdStepRad = 1e-3;
constexpr double kPenaltyFdStepRad = 2e-4;
// Points of the penalty test closer than this (m) to a kink of the penalty (a margin's zero, or two
// candidates of a minimum level) are redrawn: the stencil moves a position by at most
// 4 h H V dt ~ 0.9 m.
constexpr double kKinkClearanceM = 2.0;

const char *objectiveName(HorizonObjective o) { return o == HorizonObjective::Ecm ? "ecm" : "mii"; }

Mat4 ownTransition(double dt)
{
    Mat4 A = Mat4::Identity();
    A(0, 2) = dt;
    A(1, 3) = dt;
    return A;
}

// ---- Own look-ahead motion (MODEL.md 3, 7.7) ----

struct OwnPath {
    std::vector<std::vector<double>> headings; // [h][i]
    std::vector<std::vector<Vec2>> positions;  // [h][i]
    std::vector<std::vector<Vec2>> velocities; // [h][i]
};

bool isFree(const HorizonProblem &p, int receiver)
{
    return std::find(p.freeReceivers.begin(), p.freeReceivers.end(), receiver) != p.freeReceivers.end();
}

// theta_i,k+h = theta_i,k-1 + u_i,0 + ... + u_i,h for the free receivers, the held heading for the
// other mobile ones; r_i,k+h = r_i,k+h-1 + V dt [cos, sin]; a fixed receiver stays, v = 0.
OwnPath ownPath(const PolicyContext &c, const HorizonProblem &p, const std::vector<double> &u)
{
    const int N = c.receiverCount();
    const int H = p.steps;
    std::vector<double> theta(N);
    std::vector<Vec2> r(N);
    for (int i = 0; i < N; ++i) {
        theta[i] = isFree(p, i) ? c.receivers[i].headingRad : p.heldHeadingsRad[i];
        r[i] = c.receivers[i].positionM;
    }
    OwnPath path;
    for (int h = 0; h < H; ++h) {
        for (std::size_t f = 0; f < p.freeReceivers.size(); ++f)
            theta[p.freeReceivers[f]] += u[f * H + h];
        std::vector<Vec2> v(N, Vec2::Zero());
        for (int i = 0; i < N; ++i) {
            const ReceiverKinematics &rx = c.receivers[i];
            if (rx.mobile) {
                v[i] = rx.speedMps * Vec2(std::cos(theta[i]), std::sin(theta[i]));
                r[i] = r[i] + c.stepS * v[i];
            }
        }
        path.headings.push_back(theta);
        path.positions.push_back(r);
        path.velocities.push_back(v);
    }
    return path;
}

// ---- Own covariance recursion (MODEL.md 7.7) ----

struct OwnCosts {
    double ecm = 0.0; // ln sum_t w_t tr(W M_t,H)
    double mii = 0.0; // -sum_t w_t ln det Y_t,H-1
};

// The inverse and ln det of a symmetric positive-definite 4x4 matrix, equilibrated first
// (Y = D S D with D^2 = diag Y): Y = M^-1 + Phi spans several decades between its position and
// velocity terms, which the closed-form 4x4 inverse and determinant need not see. (Near a target,
// a few km, two correct evaluations of the recursion still differ by up to ~1e-9 relative: the
// information there is ill-conditioned whatever the scaling. The cases here stay far.)
Mat4 scaledInverse(const Mat4 &Y)
{
    const Vec4 d = Y.diagonal().cwiseSqrt().cwiseInverse();
    const Mat4 S = d.asDiagonal() * Y * d.asDiagonal();
    return d.asDiagonal() * S.inverse() * d.asDiagonal();
}

double scaledLogDet(const Mat4 &Y)
{
    const Vec4 d = Y.diagonal().cwiseSqrt().cwiseInverse();
    const Mat4 S = d.asDiagonal() * Y * d.asDiagonal();
    return std::log(S.determinant()) + Y.diagonal().array().log().sum();
}

// M_0 = P_k|k-1; Phi_h at x_k+h|k = A^h x_k|k-1, the transmitters at p_j,k + h dt u_j and the
// receivers of `path` at step h; Y_h = M_h^-1 + Phi_h, P_h = Y_h^-1, M_h+1 = A P_h A^T + Q (full
// inverses, equilibrated).
OwnCosts ownRecursion(const PolicyContext &c, const OwnPath &path)
{
    const int H = static_cast<int>(path.positions.size());
    const Mat4 A = ownTransition(c.stepS);
    const Mat4 W = c.ecmWeights.asDiagonal();
    double trace = 0.0;
    double logDet = 0.0;
    for (int t = 0; t < c.targetCount(); ++t) {
        Mat4 M = c.targets[t].P;
        Vec4 x = c.targets[t].x;
        Mat4 Y = scaledInverse(M);
        for (int h = 0; h < H; ++h) {
            Mat4 phi = Mat4::Zero();
            for (int j = 0; j < c.transmitterCount(); ++j) {
                const Vec2 p = c.transmitters[j].positionM + (h * c.stepS) * c.transmitters[j].velocityMps;
                for (int i = 0; i < c.receiverCount(); ++i) {
                    const ChannelGeometry g{p, c.transmitters[j].velocityMps, path.positions[h][i],
                                            path.velocities[h][i]};
                    const ChannelEvaluation ch = evaluateChannel(c.channelRadar(t, j, i), x, g);
                    if (ch.usable)
                        phi += channelInformation(ch);
                }
            }
            Y = scaledInverse(M) + phi;
            const Mat4 P = scaledInverse(Y);
            M = A * P * A.transpose() + c.Q;
            x = A * x;
        }
        trace += c.targets[t].weight * (W * M).trace();
        logDet += c.targets[t].weight * scaledLogDet(Y);
    }
    return {std::log(trace), -logDet};
}

// ---- Own airspace geometry (independent of core/model/ZoneGeometry) ----

// The signed distance of p to the zone (negative inside) and the gap between the two nearest
// boundary features (edges), where the distance has a kink when it is zero.
double ownSignedDistance(const Zone &zone, const Vec2 &p, double *kinkGap = nullptr)
{
    if (kinkGap)
        *kinkGap = std::numeric_limits<double>::infinity();
    if (zone.circle)
        return (p - zone.circle->centreM).norm() - zone.circle->radiusM;
    double best = std::numeric_limits<double>::infinity();
    double second = best;
    const std::vector<Vec2> &poly = zone.polygonM;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const double d = distanceToSegment(p, poly[j], poly[i]);
        if (d < best) {
            second = best;
            best = d;
        } else if (d < second) {
            second = d;
        }
    }
    const bool inside = insidePolygon(poly, p);
    if (kinkGap && inside)
        *kinkGap = second - best;
    return inside ? -best : best;
}

// The constraint margins of a look-ahead path (MODEL.md 7.6, 11): per step h and free receiver,
// the standoff from every target's predicted position A^h x, each no-fly zone's signed distance,
// the keep-in area's negated one; per pair of free receivers the separation. Out: the largest
// violation (-margin), and whether every margin and every kink of a minimum is at least
// kKinkClearanceM away.
struct OwnMargins {
    double worstViolationM = 0.0;
    int violations = 0;
    bool clearOfKinks = true;
};

OwnMargins ownMargins(const PolicyContext &c, const HorizonProblem &p, const OwnPath &path)
{
    OwnMargins out;
    const Mat4 A = ownTransition(c.stepS);
    const auto consider = [&](double margin, double kinkGap) {
        if (std::abs(margin) < kKinkClearanceM || (margin < 0.0 && kinkGap < kKinkClearanceM))
            out.clearOfKinks = false;
        if (margin < 0.0) {
            ++out.violations;
            out.worstViolationM = std::max(out.worstViolationM, -margin);
        }
    };
    std::vector<Vec4> x;
    for (const PredictedTarget &t : c.targets)
        x.push_back(t.x);
    for (int h = 0; h < p.steps; ++h) {
        for (int i : p.freeReceivers) {
            const Vec2 r = path.positions[h][i];
            if (c.standoffM > 0.0) {
                std::vector<double> d;
                for (const Vec4 &xt : x)
                    d.push_back((r - xt.head<2>()).norm());
                std::sort(d.begin(), d.end());
                const double gap = d.size() > 1 ? d[1] - d[0] : std::numeric_limits<double>::infinity();
                consider(d[0] - c.standoffM, gap);
                for (std::size_t l = 1; l < d.size(); ++l)
                    if (d[l] - c.standoffM < kKinkClearanceM && d[l] - c.standoffM > -kKinkClearanceM)
                        out.clearOfKinks = false;
            }
            if (c.airspace) {
                for (const Zone &z : c.airspace->noFly) {
                    double gap = 0.0;
                    const double m = ownSignedDistance(z, r, &gap);
                    consider(m, gap);
                }
                if (c.airspace->keepIn) {
                    double gap = 0.0;
                    const double m = -ownSignedDistance(*c.airspace->keepIn, r, &gap);
                    consider(m, std::numeric_limits<double>::infinity());
                }
            }
        }
        if (c.minSeparationM() > 0.0)
            for (std::size_t a = 0; a < p.freeReceivers.size(); ++a)
                for (std::size_t b = 0; b < a; ++b) {
                    const double d = (path.positions[h][p.freeReceivers[a]] - path.positions[h][p.freeReceivers[b]]).norm();
                    consider(d - c.minSeparationM(), std::numeric_limits<double>::infinity());
                }
        for (Vec4 &xt : x)
            xt = A * xt;
    }
    return out;
}

// ---- Cases ----

// Increments inside a fraction of the turn boxes: u[f H + h] in [-C_f, C_f] * fraction.
std::vector<double> randomIncrements(std::mt19937_64 &rng, const PolicyContext &c, const HorizonProblem &p,
                                     double fraction = 1.0)
{
    std::vector<double> u;
    for (int i : p.freeReceivers) {
        const double C = fraction * c.receivers[i].maxTurnRad;
        for (int h = 0; h < p.steps; ++h)
            u.push_back(uniform(rng, -C, C));
    }
    return u;
}

void setFloors(Scenario &s, bool on)
{
    s.measurement.floorDelayS = on ? kFloorDelayS : 0.0;
    s.measurement.floorDopplerHz = on ? kFloorDopplerHz : 0.0;
}

void moveTransmitters(std::mt19937_64 &rng, Scenario &s)
{
    for (Transmitter &tx : s.transmitters)
        tx.velocityMps = Vec2(uniform(rng, -80.0, 80.0), uniform(rng, -80.0, 80.0));
}

// What the tests rely on reaching the context: the floors (in the radar constants, scaled units),
// the target weights, and the moving transmitters at step k = 1.
bool contextCarriesTheScenario(const Case &c, const PolicyContext &context, QString *why)
{
    const Scenario &s = c.scenario;
    for (int t = 0; t < context.targetCount(); ++t)
        if (context.targets[t].weight != s.targets[t].weight) {
            *why = QStringLiteral("target %1: weight %2 in the context, %3 in the scenario")
                       .arg(t).arg(context.targets[t].weight).arg(s.targets[t].weight);
            return false;
        }
    for (int t = 0; t < context.targetCount(); ++t)
        for (int j = 0; j < context.transmitterCount(); ++j)
            for (int i = 0; i < context.receiverCount(); ++i) {
                const ChannelRadar &r = context.channelRadar(t, j, i);
                const double range = kSpeedOfLightMps * s.measurement.floorDelayS;
                const double rate = s.transmitters[j].wavelengthM() * s.measurement.floorDopplerHz;
                if (std::abs(r.floorRangeVarM2 - range * range) > 1e-12 * range * range ||
                    std::abs(r.floorRateVarM2S2 - rate * rate) > 1e-12 * rate * rate) {
                    *why = QStringLiteral("channel (%1, %2, %3): floors not in the radar constants").arg(t).arg(j).arg(i);
                    return false;
                }
            }
    for (int j = 0; j < context.transmitterCount(); ++j)
        if ((context.transmitters[j].positionM - (s.transmitters[j].positionM + s.time.stepS * s.transmitters[j].velocityMps))
                .norm() > 1e-9) {
            *why = QStringLiteral("transmitter %1 not at step 1").arg(j);
            return false;
        }
    return true;
}

// The receivers in a row across a common direction (2 km apart, headings within 8 deg of it), the
// first target 9 km ahead crossing their path, and constraints that a straight flight breaks
// within the horizon but the first step keeps: the standoff 600 m inside the closest first step
// end, a no-fly circle (r = 300 m) 6.5 V dt ahead of receiver 0, a square no-fly polygon (half side
// 250 m, turned at random) 6.5 V dt ahead of receiver 1, a keep-in circle (r = 25 km) whose
// boundary is ~700 m ahead of the row, and, with tight, a separation 10% above the receivers'
// spacing (else 60% of it, which they keep).
Case constrainedCase(std::mt19937_64 &rng, int receivers, int transmitters, int targets, bool tight)
{
    CaseShape shape;
    shape.receivers = receivers;
    shape.transmitters = transmitters;
    shape.targets = targets;
    shape.gridPoints = receivers > 2 ? 15 : 31;
    Case c = paperLikeCase(rng, shape);
    Scenario &s = c.scenario;
    const double course = uniform(rng, -kPi, kPi);
    const Vec2 dir = unitVector(course);
    const Vec2 side(-dir.y(), dir.x());
    const Vec2 base = Vec2(10e3, 20e3) + Vec2(uniform(rng, -3e3, 3e3), uniform(rng, -3e3, 3e3));
    Vec2 mid = Vec2::Zero();
    for (int i = 0; i < receivers; ++i) {
        Receiver &rx = s.receivers[i];
        rx.positionM = base + 2000.0 * i * side + uniform(rng, -100.0, 100.0) * dir;
        rx.headingDeg = radToDeg(wrapAngle(course + degToRad(uniform(rng, -8.0, 8.0))));
        mid += rx.positionM / receivers;
    }
    Target &target = s.targets[0];
    target.positionM = mid + 9000.0 * dir + uniform(rng, -1500.0, 1500.0) * side;
    target.headingDeg = radToDeg(wrapAngle(course + (rng() % 2 ? 0.5 : -0.5) * kPi + degToRad(uniform(rng, -20.0, 20.0))));
    c.x[0] = target.initialState();

    const double L = s.receivers[0].speedMps * s.time.stepS;
    double closest = std::numeric_limits<double>::infinity();
    for (const Receiver &rx : s.receivers)
        for (const Vec4 &x : c.x)
            closest = std::min(closest, (rx.positionM + L * unitVector(degToRad(rx.headingDeg)) - x.head<2>()).norm());
    s.policy.standoffM = closest - 600.0;

    Airspace &a = s.airspace;
    const Receiver &r0 = s.receivers[0];
    a.noFly.push_back(circleZone("disc", r0.positionM + 6.5 * L * unitVector(degToRad(r0.headingDeg)), 300.0));
    const Receiver &r1 = s.receivers[1];
    const Vec2 squareCentre = r1.positionM + 6.5 * L * unitVector(degToRad(r1.headingDeg));
    const double turn = uniform(rng, 0.0, kPi / 2.0);
    std::vector<Vec2> square;
    for (int k = 0; k < 4; ++k)
        square.push_back(squareCentre + 250.0 * std::sqrt(2.0) * unitVector(turn + kPi / 4.0 + k * kPi / 2.0));
    if (rng() % 2)
        std::reverse(square.begin(), square.end());
    a.noFly.push_back(polygonZone("square", square));
    const double keepRadius = 25e3;
    a.keepIn = circleZone("area", mid - (keepRadius - 700.0) * dir, keepRadius);
    double spacing = std::numeric_limits<double>::infinity();
    for (int i = 0; i < receivers; ++i)
        for (int j = 0; j < i; ++j)
            spacing = std::min(spacing, (s.receivers[i].positionM - s.receivers[j].positionM).norm());
    a.minSeparationM = (tight ? 1.1 : 0.6) * spacing;
    return c;
}

// Tolerance of the gradient checks: |g - fd|_inf <= kGradientRelTol * max(|fd|_inf, kGradientFloor)
// + kNoiseFactor * 1.05 sigma / h (kNoiseFactor standard deviations of the extrapolation's noise).
constexpr double kGradientRelTol = 1e-7;
constexpr double kGradientFloor = 1e-2;
constexpr double kNoiseFactor = 10.0;
// The cost's rounding noise may not exceed this relative to max(1, |f|): a sanity bound on the
// tolerance's noise term (a smooth cost in double precision; even a naive information recursion
// with closed-form 4x4 inverses stays below 1e-8 in these cases).
constexpr double kMaxRelativeNoise = 1e-7;

// The rounding noise of horizonCost near u: the RMS of the second differences of 21 costs 1e-7 rad
// apart along a fixed direction (their smooth part is ~1e-14 f''), divided by sqrt(6).
double costNoise(const HorizonProblem &p, const std::vector<double> &u)
{
    std::vector<double> direction(u.size());
    double norm = 0.0;
    for (std::size_t k = 0; k < u.size(); ++k) {
        direction[k] = std::sin(1.0 + 2.3 * static_cast<double>(k));
        norm += direction[k] * direction[k];
    }
    std::vector<double> f;
    std::vector<double> v(u.size());
    for (int s = -10; s <= 10; ++s) {
        for (std::size_t k = 0; k < u.size(); ++k)
            v[k] = u[k] + s * 1e-7 * direction[k] / std::sqrt(norm);
        f.push_back(horizonCost(p, v));
    }
    double sum = 0.0;
    for (std::size_t s = 1; s + 1 < f.size(); ++s) {
        const double d2 = f[s + 1] - 2.0 * f[s] + f[s - 1];
        sum += d2 * d2;
    }
    return std::sqrt(sum / static_cast<double>(f.size() - 2) / 6.0);
}

struct GradientCheck {
    double maxAbsError = 0.0;  // |g - fd|_inf
    double gradientNorm = 0.0; // |fd|_inf
    double noise = 0.0;        // sigma of the cost
    double allowed = 0.0;      // the tolerance
    double cost = 0.0;
    std::size_t worstIndex = 0;
    double worstAnalytic = 0.0;
    double worstFd = 0.0;
    double worstFdCoarse = 0.0; // D(2h) there, for the report
    bool passed() const { return maxAbsError <= allowed; }
    double relative() const { return maxAbsError / std::max(gradientNorm, kGradientFloor); }
    QString report() const
    {
        return QStringLiteral("|g - fd|_inf = %1 (allowed %2), |fd|_inf = %3, cost %4, noise %5; worst u[%6]: "
                              "g %7, fd %8, D(2h) %9")
            .arg(maxAbsError).arg(allowed).arg(gradientNorm).arg(cost, 0, 'g', 15).arg(noise).arg(worstIndex)
            .arg(worstAnalytic, 0, 'g', 12).arg(worstFd, 0, 'g', 12).arg(worstFdCoarse, 0, 'g', 12);
    }
};

GradientCheck checkGradient(const HorizonProblem &p, const std::vector<double> &u, const std::vector<double> &g,
                            double h = kFdStepRad)
{
    GradientCheck out;
    out.cost = horizonCost(p, u);
    out.noise = costNoise(p, u);
    std::vector<double> v = u;
    std::vector<double> fd(u.size());
    std::vector<double> coarse(u.size());
    for (std::size_t k = 0; k < u.size(); ++k) {
        const auto at = [&](double offset) {
            v[k] = u[k] + offset;
            const double f = horizonCost(p, v);
            v[k] = u[k];
            return f;
        };
        const auto D = [&](double step) { return (8.0 * (at(step) - at(-step)) - (at(2.0 * step) - at(-2.0 * step))) / (12.0 * step); };
        coarse[k] = D(2.0 * h);
        fd[k] = (16.0 * D(h) - coarse[k]) / 15.0;
        out.gradientNorm = std::max(out.gradientNorm, std::abs(fd[k]));
        if (std::abs(g[k] - fd[k]) >= out.maxAbsError) {
            out.maxAbsError = std::abs(g[k] - fd[k]);
            out.worstIndex = k;
            out.worstAnalytic = g[k];
            out.worstFd = fd[k];
            out.worstFdCoarse = coarse[k];
        }
    }
    out.allowed = kGradientRelTol * std::max(out.gradientNorm, kGradientFloor) + kNoiseFactor * 1.05 * out.noise / h;
    return out;
}

// The worst of many gradient checks, for the report.
struct WorstGradient {
    double relative = 0.0;   // |g - fd|_inf / max(|fd|_inf, kGradientFloor)
    double ofAllowed = 0.0;  // |g - fd|_inf / tolerance
    double noise = 0.0;      // largest sigma / max(1, |f|)
    QString where;
    void note(const GradientCheck &c, const QString &at)
    {
        if (c.relative() > relative) {
            relative = c.relative();
            where = at;
        }
        ofAllowed = std::max(ofAllowed, c.maxAbsError / c.allowed);
        noise = std::max(noise, c.noise / std::max(1.0, std::abs(c.cost)));
    }
    QString summary() const
    {
        return QStringLiteral("worst |g - fd|_inf / max(|fd|_inf, %1) = %2 (%3); worst error / tolerance %4; "
                              "largest relative cost noise %5")
            .arg(kGradientFloor).arg(relative, 0, 'g', 3).arg(where).arg(ofAllowed, 0, 'g', 3).arg(noise, 0, 'g', 3);
    }
};

QString describe(const Case &c, int n, HorizonObjective o, int H, const HorizonProblem &p)
{
    return QStringLiteral("case %1 (%2 receivers, %3 fixed, %4 transmitters, %5 targets, floors %6), %7 H = %8, %9 free")
        .arg(n)
        .arg(c.scenario.receivers.size())
        .arg(c.scenario.receivers.size() - c.scenario.mobileReceiverCount())
        .arg(c.scenario.transmitters.size())
        .arg(c.scenario.targets.size())
        .arg(QLatin1String(c.scenario.measurement.floorDelayS > 0.0 ? "on" : "off"))
        .arg(QString::fromLatin1(objectiveName(o)))
        .arg(H)
        .arg(p.freeReceivers.size());
}

// The shapes the unconstrained tests cycle through: 2 and 3 receivers (one with a fixed receiver),
// 1 and 2 transmitters, 1 and 2 targets.
const CaseShape kShapes[] = {
    {2, 0, 1, 1, 20.0, 41, 0.0}, {3, 1, 1, 1, 20.0, 41, 0.0}, {2, 0, 2, 1, 20.0, 41, 0.0},
    {2, 0, 1, 2, 20.0, 41, 0.0}, {3, 0, 2, 2, 20.0, 41, 0.0}, {3, 0, 1, 1, 20.0, 41, 0.0},
    {2, 0, 2, 2, 20.0, 41, 0.0}, {3, 1, 2, 2, 20.0, 41, 0.0},
};
constexpr int kShapeCount = static_cast<int>(sizeof(kShapes) / sizeof(kShapes[0]));

// Case n of the unconstrained tests: shape n % 8, floors in every second block of eight, moving
// transmitters every fifth case, position-heavier ECM weights every third.
Case unconstrainedCase(std::mt19937_64 &rng, int n)
{
    Case c = paperLikeCase(rng, kShapes[n % kShapeCount]);
    setFloors(c.scenario, (n / kShapeCount) % 2 == 1);
    if (n % 5 == 2)
        moveTransmitters(rng, c.scenario);
    if (n % 3 == 0)
        c.scenario.policy.ecmWeights = Vec4(1.0, 1.0, uniform(rng, 0.1, 3.0), uniform(rng, 0.1, 3.0));
    return c;
}

// A paper-like case with three receivers where the one closest to the target cannot keep the
// standoff (d_min 300 m beyond its distance: no heading of its box reaches it), so that
// makeHeadingProblem holds it at its farthest heading, while the others (at least 2 km farther)
// stay free. The geometry stays far from the target, where the recursion is well conditioned.
Case heldCase(std::mt19937_64 &rng, int transmitters, int *held)
{
    for (;;) {
        CaseShape shape;
        shape.receivers = 3;
        shape.transmitters = transmitters;
        Case c = paperLikeCase(rng, shape);
        std::vector<std::pair<double, int>> d;
        for (int i = 0; i < 3; ++i)
            d.push_back({(c.scenario.receivers[i].positionM - c.x[0].head<2>()).norm(), i});
        std::sort(d.begin(), d.end());
        if (d[1].first - d[0].first < 2000.0)
            continue;
        c.scenario.policy.standoffM = d[0].first + 300.0;
        *held = d[0].second;
        return c;
    }
}

} // namespace

class TestRecedingHorizon : public QObject {
    Q_OBJECT

private slots:
    void gradientMatchesFiniteDifferences();
    void penaltyGradientMatchesFiniteDifferences();
    void oneStepIsTheGreedyCost();
    void twoStepsMatchAHandRecursion();
    void plannerFirstStepIsFeasible();
};

// For 40 random cases and every H in {1, 2, 5, 10} and both objectives: the analytic gradient of
// horizonCost (penalty off) against central differences at random increments inside the boxes.
void TestRecedingHorizon::gradientMatchesFiniteDifferences()
{
    std::mt19937_64 rng(0x5eed7007);
    WorstGradient worst;
    int checks = 0;
    for (int n = 0; n < 40; ++n) {
        const Case c = unconstrainedCase(rng, n);
        const PolicyContext context = c.context();
        QString why;
        QVERIFY2(contextCarriesTheScenario(c, context, &why), qPrintable(why));
        for (int H : {1, 2, 5, 10}) {
            for (HorizonObjective objective : {HorizonObjective::Ecm, HorizonObjective::Mii}) {
                const HorizonProblem problem = makeHorizonProblem(context, objective, H);
                QCOMPARE(problem.context, &context);
                QCOMPARE(problem.steps, H);
                QVERIFY(problem.objective == objective);
                QCOMPARE(problem.penaltyPerM2, 0.0);
                QVERIFY(problem.freeReceivers == context.mobileReceivers()); // nothing constrains them
                const std::vector<double> u = randomIncrements(rng, context, problem);
                std::vector<double> g;
                const double cost = horizonCost(problem, u, &g);
                const QString where = describe(c, n, objective, H, problem);
                QVERIFY2(std::isfinite(cost), qPrintable(where));
                QVERIFY2(g.size() == u.size(), qPrintable(where));
                const double plain = horizonCost(problem, u);
                QVERIFY2(std::abs(plain - cost) <= 1e-13 * std::max(1.0, std::abs(cost)), qPrintable(where));
                const GradientCheck check = checkGradient(problem, u, g);
                worst.note(check, where);
                QVERIFY2(check.noise <= kMaxRelativeNoise * std::max(1.0, std::abs(check.cost)),
                         qPrintable(where + QStringLiteral(": noisy cost: ") + check.report()));
                QVERIFY2(check.passed(), qPrintable(where + QStringLiteral(": ") + check.report()));
                ++checks;
            }
        }
    }
    qInfo("%d gradients: %s", checks, qPrintable(worst.summary()));
}

// The same with the constraint penalty switched on (1e-4 per m^2) and every kind of constraint
// binding somewhere on the horizon: the standoff, a no-fly circle and polygon, the keep-in circle,
// a separation above the receivers' spacing. The penalised cost exceeds the plain one by at least
// the penalty of the worst violation this file finds on the path (own geometry), and its gradient
// matches central differences at points clear of the penalty's kinks.
void TestRecedingHorizon::penaltyGradientMatchesFiniteDifferences()
{
    std::mt19937_64 rng(0xfe11a7e5);
    constexpr double kPenalty = 1e-4;
    WorstGradient worst;
    int checks = 0;
    int redrawn = 0;
    int freeTotal = 0;
    int possibleTotal = 0;
    double smallestRatio = std::numeric_limits<double>::infinity();
    for (int n = 0; n < 16; ++n) {
        const int receivers = 2 + n % 2;
        Case c = constrainedCase(rng, receivers, 1 + (n / 2) % 2, 1 + (n / 4) % 2, true);
        setFloors(c.scenario, (n / 8) % 2 == 1);
        const PolicyContext context = c.context();
        QVERIFY(context.standoffM > 0.0 && context.hasZones() && context.minSeparationM() > 0.0);
        for (int H : {5, 10}) {
            for (HorizonObjective objective : {HorizonObjective::Ecm, HorizonObjective::Mii}) {
                HorizonProblem plain = makeHorizonProblem(context, objective, H);
                plain.penaltyPerM2 = 0.0; // (makeHorizonProblem switches the penalty on for a constrained context)
                freeTotal += static_cast<int>(plain.freeReceivers.size());
                possibleTotal += receivers;
                if (plain.freeReceivers.empty())
                    continue;
                HorizonProblem problem = plain;
                problem.penaltyPerM2 = kPenalty;
                const QString where = describe(c, n, objective, H, problem);
                std::vector<double> u;
                OwnMargins margins;
                for (int attempt = 0;; ++attempt) {
                    u = randomIncrements(rng, context, problem, 1.0 / 3.0);
                    margins = ownMargins(context, problem, ownPath(context, problem, u));
                    if (margins.clearOfKinks)
                        break;
                    ++redrawn;
                    QVERIFY2(attempt < 50, qPrintable(where + QStringLiteral(": no point clear of the kinks")));
                }
                std::vector<double> g;
                const double cost = horizonCost(problem, u, &g);
                const double unpenalised = horizonCost(plain, u);
                QVERIFY2(std::isfinite(cost) && std::isfinite(unpenalised), qPrintable(where));
                QVERIFY2(g.size() == u.size(), qPrintable(where));
                if (margins.violations > 0) {
                    const double floor = kPenalty * margins.worstViolationM * margins.worstViolationM;
                    QVERIFY2(cost > unpenalised && cost - unpenalised >= floor * (1.0 - 1e-9),
                             qPrintable(QStringLiteral("%1: penalised %2, plain %3, worst violation %4 m (penalty >= %5)")
                                            .arg(where).arg(cost, 0, 'g', 17).arg(unpenalised, 0, 'g', 17)
                                            .arg(margins.worstViolationM).arg(floor)));
                    smallestRatio = std::min(smallestRatio, (cost - unpenalised) / floor);
                }
                const GradientCheck check = checkGradient(problem, u, g, kPenaltyFdStepRad);
                worst.note(check, where);
                QVERIFY2(check.noise <= kMaxRelativeNoise * std::max(1.0, std::abs(check.cost)),
                         qPrintable(where + QStringLiteral(": noisy cost: ") + check.report()));
                QVERIFY2(check.passed(), qPrintable(QStringLiteral("%1: %2 violations (worst %3 m): %4")
                                                        .arg(where).arg(margins.violations)
                                                        .arg(margins.worstViolationM).arg(check.report())));
                ++checks;
            }
        }
    }
    // The geometry leaves most receivers free (a first step that keeps every constraint).
    QVERIFY2(freeTotal * 4 >= possibleTotal * 3, qPrintable(QStringLiteral("%1 of %2 free").arg(freeTotal).arg(possibleTotal)));
    QVERIFY(checks >= 48);
    qInfo("%d penalised gradients (%d of %d receivers free, %d points redrawn off a kink): %s; smallest "
          "(penalised - plain) / (p * worst violation^2) = %.4g",
          checks, freeTotal, possibleTotal, redrawn, qPrintable(worst.summary()), smallestRatio);
}

// H = 1 is the greedy step (MODEL.md 7.7): ECM's ln J of eq. (17) and MII's prior form
// -sum_t w_t ln det(P^-1 + Phi_t), at theta_i = theta_i,k-1 + u_i, and the gradients are those of
// PolicyObjectives' (d ln J/du = (dJ/dtheta) / J).
void TestRecedingHorizon::oneStepIsTheGreedyCost()
{
    std::mt19937_64 rng(0x0e5e7e91);
    double worstCost = 0.0;
    double worstGradient = 0.0;
    for (int n = 0; n < 24; ++n) {
        const Case c = unconstrainedCase(rng, n);
        const PolicyContext context = c.context();
        for (HorizonObjective objective : {HorizonObjective::Ecm, HorizonObjective::Mii}) {
            const HorizonProblem problem = makeHorizonProblem(context, objective, 1);
            const QString where = describe(c, n, objective, 1, problem);
            const std::vector<double> u = randomIncrements(rng, context, problem);
            std::vector<double> headings = context.previousHeadings();
            for (std::size_t f = 0; f < problem.freeReceivers.size(); ++f)
                headings[problem.freeReceivers[f]] += u[f];

            const HorizonPath path = horizonPath(problem, u);
            QVERIFY2(path.headingsRad.size() == 1 && path.positionsM.size() == 1, qPrintable(where));
            QVERIFY2(path.headingsRad[0].size() == headings.size() && path.positionsM[0].size() == headings.size(),
                     qPrintable(where));
            for (int i = 0; i < context.receiverCount(); ++i) {
                if (context.receivers[i].mobile)
                    QVERIFY2(std::abs(path.headingsRad[0][i] - headings[i]) <= 1e-14, qPrintable(where));
                QVERIFY2((path.positionsM[0][i] - context.receiverAt(i, headings[i]).positionM).norm() <= 1e-9,
                         qPrintable(where));
            }

            std::vector<double> g;
            const double cost = horizonCost(problem, u, &g);
            std::vector<double> greedyGradient;
            double expected = 0.0;
            std::vector<double> expectedGradient(u.size());
            if (objective == HorizonObjective::Ecm) {
                const double J = ecmCost(context, headings, &greedyGradient);
                expected = std::log(J);
                for (std::size_t f = 0; f < u.size(); ++f)
                    expectedGradient[f] = greedyGradient[problem.freeReceivers[f]] / J;
            } else {
                expected = -miiCost(context, headings, std::vector<char>(context.targets.size(), 1), &greedyGradient);
                for (std::size_t f = 0; f < u.size(); ++f)
                    expectedGradient[f] = -greedyGradient[problem.freeReceivers[f]];
            }
            const double costError = std::abs(cost - expected) / std::max(1.0, std::abs(expected));
            worstCost = std::max(worstCost, costError);
            QVERIFY2(costError <= 1e-12, qPrintable(QStringLiteral("%1: horizon %2, greedy %3")
                                                        .arg(where).arg(cost, 0, 'g', 17).arg(expected, 0, 'g', 17)));
            double scale = kGradientFloor;
            double error = 0.0;
            for (std::size_t f = 0; f < u.size(); ++f) {
                scale = std::max(scale, std::abs(expectedGradient[f]));
                error = std::max(error, std::abs(g[f] - expectedGradient[f]));
            }
            worstGradient = std::max(worstGradient, error / scale);
            QVERIFY2(error <= 1e-9 * scale, qPrintable(QStringLiteral("%1: gradient error %2, scale %3")
                                                           .arg(where).arg(error).arg(scale)));
        }
    }
    qInfo("H = 1 against the greedy objectives: worst relative cost error %.3g, gradient error %.3g", worstCost,
          worstGradient);
}

// H = 2 and 3 against the recursion of MODEL.md 7.7 written out here: the receivers moved step by
// step (a fixed one staying, a held one straight on at its held heading), the transmitters at p_j,k + h dt u_j, the targets at A^h x, Phi_h
// from evaluateChannel + channelInformation, full inverses. Costs to 1e-9 relative, the path's
// positions to 1e-9 m.
void TestRecedingHorizon::twoStepsMatchAHandRecursion()
{
    std::mt19937_64 rng(0x2a57e95);
    double worstCost = 0.0;
    double worstPositionM = 0.0;
    int heldChecked = 0;
    for (int n = 0; n < 20; ++n) {
        // The last four with a receiver held at its farthest heading (flying straight on along it).
        const bool withHeld = n >= 16;
        int held = -1;
        Case c = withHeld ? heldCase(rng, 1 + n % 2, &held) : unconstrainedCase(rng, n);
        if (n % 2 == 1)
            moveTransmitters(rng, c.scenario); // half of them airborne
        const PolicyContext context = c.context();
        for (int H : {2, 3}) {
            for (HorizonObjective objective : {HorizonObjective::Ecm, HorizonObjective::Mii}) {
                HorizonProblem problem = makeHorizonProblem(context, objective, H);
                problem.penaltyPerM2 = 0.0; // the recursion alone
                const QString where = describe(c, n, objective, H, problem);
                if (withHeld) {
                    const HeadingProblem greedy = makeHeadingProblem(context);
                    QVERIFY2(problem.freeReceivers == greedy.freeReceivers && problem.heldHeadingsRad == greedy.heldHeadingsRad,
                             qPrintable(where));
                    QVERIFY2(problem.freeReceivers.size() == 2 && !isFree(problem, held), qPrintable(where));
                    QVERIFY2(std::abs(wrapAngle(problem.heldHeadingsRad[held] - context.receivers[held].headingRad)) > 1e-6,
                             qPrintable(where + QStringLiteral(": the held heading is the previous one")));
                    ++heldChecked;
                } else {
                    QVERIFY2(problem.freeReceivers == context.mobileReceivers(), qPrintable(where));
                }
                const std::vector<double> u = randomIncrements(rng, context, problem);
                const OwnPath own = ownPath(context, problem, u);
                const OwnCosts expected = ownRecursion(context, own);

                const HorizonPath path = horizonPath(problem, u);
                QVERIFY2(static_cast<int>(path.positionsM.size()) == H && static_cast<int>(path.headingsRad.size()) == H,
                         qPrintable(where));
                for (int h = 0; h < H; ++h) {
                    QVERIFY2(path.positionsM[h].size() == context.receivers.size(), qPrintable(where));
                    QVERIFY2(path.headingsRad[h].size() == context.receivers.size(), qPrintable(where));
                    for (int i = 0; i < context.receiverCount(); ++i) {
                        const double d = (path.positionsM[h][i] - own.positions[h][i]).norm();
                        worstPositionM = std::max(worstPositionM, d);
                        QVERIFY2(d <= 1e-9, qPrintable(QStringLiteral("%1: step %2 receiver %3 off by %4 m")
                                                           .arg(where).arg(h).arg(i).arg(d)));
                        if (context.receivers[i].mobile)
                            QVERIFY2(std::abs(path.headingsRad[h][i] - own.headings[h][i]) <= 1e-13,
                                     qPrintable(QStringLiteral("%1: step %2 receiver %3 heading").arg(where).arg(h).arg(i)));
                    }
                }
                const double cost = horizonCost(problem, u);
                const double want = objective == HorizonObjective::Ecm ? expected.ecm : expected.mii;
                const double error = std::abs(cost - want) / std::max(1.0, std::abs(want));
                worstCost = std::max(worstCost, error);
                QVERIFY2(error <= 1e-9, qPrintable(QStringLiteral("%1: horizonCost %2, own recursion %3")
                                                       .arg(where).arg(cost, 0, 'g', 17).arg(want, 0, 'g', 17)));
            }
        }
    }
    QCOMPARE(heldChecked, 16);
    qInfo("H = 2, 3 against the hand recursion (%d problems with a held receiver): worst relative cost error %.3g, "
          "worst position error %.3g m", heldChecked, worstCost, worstPositionM);
}

// HorizonPlanner(ECM, 5) over four consecutive steps of contexts with the standoff, no-fly zones,
// a keep-in area and a separation the receivers keep, given the H = 1 ECM policy's choice: every
// applied heading is inside its turn box and exactly feasible (the context's own tests), the
// receivers are separated, a fixed receiver keeps its heading, and the plan has five steps (its
// first the applied headings, unless the greedy choice replaced it).
void TestRecedingHorizon::plannerFirstStepIsFeasible()
{
    std::mt19937_64 rng(0x9a7a11e7);
    int decisions = 0;
    int judged = 0;
    int planned = 0;
    for (int n = 0; n < 8; ++n) {
        const int receivers = 2 + n % 2;
        Case c = constrainedCase(rng, receivers, 1 + (n / 2) % 2, 1 + (n / 4) % 2, false);
        if (n == 5)
            c.scenario.receivers.back().mobile = false; // one fixed receiver
        setFloors(c.scenario, n % 2 == 0);
        Scenario &s = c.scenario;
        std::vector<ReceiverKinematics> rx = initialReceivers(s);
        std::vector<TargetPrediction> predictions;
        for (std::size_t t = 0; t < c.x.size(); ++t)
            predictions.push_back({c.x[t], c.P[t]});
        HorizonPlanner planner(HorizonObjective::Ecm, 5);
        const std::unique_ptr<HeadingPolicy> greedyPolicy = makeEcmOrMii(QStringLiteral("ecm"), s, SolverKind::Auto);
        for (int k = 1; k <= 4; ++k) {
            const PolicyContext context = makePolicyContext(s, k, rx, predictions, channelRadars(s));
            const std::vector<double> greedy = greedyPolicy->decide(context).headingsRad;
            bool greedyFeasible = context.separated(greedy);
            for (int i : context.mobileReceivers())
                greedyFeasible = greedyFeasible && context.headingFeasible(i, greedy[i], true);
            const std::vector<double> headings = planner.decide(context, greedy);
            const QString where = QStringLiteral("case %1 step %2").arg(n).arg(k);
            ++decisions;
            QString why;
            QVERIFY2(insideTurnBoxes(context, headings, &why), qPrintable(where + QStringLiteral(": ") + why));
            for (int i = 0; i < context.receiverCount(); ++i) {
                if (!context.receivers[i].mobile)
                    continue;
                // Inside [lo, hi] up to whole turns (a heading may come back wrapped).
                const HeadingInterval box = context.turnBox(i);
                const double middle = 0.5 * (box.loRad + box.hiRad);
                QVERIFY2(std::abs(wrapAngle(headings[i] - middle)) <= 0.5 * (box.hiRad - box.loRad) + 1e-12,
                         qPrintable(QStringLiteral("%1: receiver %2 outside [%3, %4] at %5")
                                        .arg(where).arg(i).arg(box.loRad).arg(box.hiRad).arg(headings[i])));
            }
            const std::vector<std::vector<Vec2>> &plan = planner.plannedPositionsM();
            QVERIFY2(plan.size() == 5, qPrintable(where));
            for (const std::vector<Vec2> &step : plan)
                QVERIFY2(step.size() == context.receivers.size(), qPrintable(where));
            if (headings != greedy) {
                ++planned;
                for (int i = 0; i < context.receiverCount(); ++i)
                    QVERIFY2((plan[0][i] - context.receiverAt(i, headings[i]).positionM).norm() <= 1e-6,
                             qPrintable(QStringLiteral("%1: receiver %2 applied a heading that is not the plan's first")
                                            .arg(where).arg(i)));
            }
            if (greedyFeasible) {
                ++judged;
                for (int i : context.mobileReceivers())
                    QVERIFY2(context.headingFeasible(i, headings[i], true),
                             qPrintable(QStringLiteral("%1: receiver %2's heading %3 deg breaks the standoff or a zone")
                                            .arg(where).arg(i).arg(radToDeg(headings[i]))));
                QVERIFY2(context.separated(headings), qPrintable(where + QStringLiteral(": not separated")));
            }
            // On to the next step: the receivers fly the headings, the targets are predicted and
            // updated by the information at the new positions.
            const std::vector<Mat4> phi = informationAt(context, headings);
            for (int i = 0; i < context.receiverCount(); ++i)
                rx[i] = context.receiverAt(i, headings[i]);
            for (std::size_t t = 0; t < predictions.size(); ++t) {
                const Mat4 posterior = (context.targets[t].information + phi[t]).inverse();
                predictions[t].x = context.A * predictions[t].x;
                predictions[t].P = context.A * posterior * context.A.transpose() + context.Q;
            }
        }
    }
    QVERIFY2(judged * 4 >= decisions * 3, qPrintable(QStringLiteral("greedy feasible in only %1 of %2 steps")
                                                         .arg(judged).arg(decisions)));
    qInfo("%d planner decisions (%d with a feasible greedy choice, %d applied the plan's first step)", decisions,
          judged, planned);
}

QTEST_GUILESS_MAIN(TestRecedingHorizon)
#include "tst_recedinghorizon.moc"
