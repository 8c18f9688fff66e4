#pragma once
// Helpers shared by the ECM and MII tests (tst_headinggrid, tst_ecmmii): paper-like cases at
// random and the policy's view of them, and a brute-force grid written out independently of
// HeadingGrid.
#include "policy/EcmPolicy.h"
#include "filter/Ekf.h"
#include "policy/HeadingGrid.h"
#include "policy/HeadingQuasiNewton.h"
#include "policy/MiiPolicy.h"
#include "policy/PolicyObjectives.h"
#include "policy/PolicyRegistry.h"
#include "radar/RadarEquation.h"
#include "TestSupport.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <QtTest>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

namespace msts::test {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Two costs are the same to this relative tolerance. The grid and the brute force build their
// candidates with different rounding (1e-16 rad), and ln det Phi of an ill-conditioned Phi moves
// by 1e-9 under that; neighbouring grid points differ by far more than 1e-7.
inline constexpr double kSameCost = 1e-7;

// A scenario and the predictions a policy sees.
struct Case {
    Scenario scenario;
    std::vector<Vec4> x;
    std::vector<Mat4> P;
    PolicyContext context() const { return policyContext(scenario, x, P); }
};

inline double uniform(std::mt19937_64 &rng, double lo, double hi)
{
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline Mat4 randomCovariance(std::mt19937_64 &rng)
{
    std::normal_distribution<double> normal;
    Mat4 L;
    for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k)
            L(r, k) = normal(rng);
    L.topRows<2>() *= 4.0;
    L.bottomRows<2>() *= 0.5;
    return L * L.transpose() + Vec4(15.0, 15.0, 0.3, 0.3).asDiagonal().toDenseMatrix();
}

struct CaseShape {
    int receivers = 2;
    int fixedReceivers = 0; // the last ones are not mobile
    int transmitters = 1;
    int targets = 1;
    double turnDeg = 20.0;
    int gridPoints = 41;
    double standoffM = 0.0;
};

// Like the paper scenario (sec. 10), perturbed: the transmitter near the origin, the receivers
// around (10, 20) km and (10, 10) km (more on a line below them), the targets around (0, 50) km at
// 100 m/s, random headings and predicted covariances.
inline Case paperLikeCase(std::mt19937_64 &rng, const CaseShape &shape)
{
    Case c;
    Scenario &s = c.scenario;
    for (int j = 0; j < shape.transmitters; ++j) {
        Transmitter tx;
        tx.positionM = j == 0 ? Vec2(uniform(rng, -2e3, 2e3), uniform(rng, -2e3, 2e3))
                              : Vec2(uniform(rng, 20e3, 30e3), uniform(rng, -5e3, 5e3));
        s.transmitters.push_back(tx);
    }
    for (int i = 0; i < shape.receivers; ++i) {
        Receiver rx;
        const Vec2 nominal = i == 0 ? Vec2(10e3, 20e3) : Vec2(10e3, 10e3 - 8e3 * (i - 1));
        rx.positionM = nominal + Vec2(uniform(rng, -5e3, 5e3), uniform(rng, -5e3, 5e3));
        rx.headingDeg = uniform(rng, -180.0, 180.0);
        rx.maxTurnDegPerStep = shape.turnDeg;
        rx.mobile = i < shape.receivers - shape.fixedReceivers;
        s.receivers.push_back(rx);
    }
    for (int t = 0; t < shape.targets; ++t) {
        Target target;
        target.positionM = Vec2(0.0, 50e3) + Vec2(uniform(rng, -10e3, 10e3), uniform(rng, -10e3, 10e3));
        target.headingDeg = uniform(rng, -180.0, 180.0);
        target.weight = t == 0 ? 1.0 : uniform(rng, 0.5, 2.0);
        s.targets.push_back(target);
        c.x.push_back(target.initialState());
        c.P.push_back(randomCovariance(rng));
    }
    s.policy.gridPoints = shape.gridPoints;
    s.policy.standoffM = shape.standoffM;
    return c;
}

// Close to a target for the standoff (d_min = 2 km, V dt = 113 m): receiver 0 at 2.02..2.1 km,
// flying roughly at the target, so part of its turn box is forbidden; receiver 1 at 1.2..1.8 km,
// where no heading keeps 2 km; receiver 2 (if any) far away.
inline Case standoffCase(std::mt19937_64 &rng, int receivers)
{
    CaseShape shape;
    shape.receivers = receivers;
    shape.standoffM = 2000.0;
    Case c = paperLikeCase(rng, shape);
    const Vec2 target = c.scenario.targets[0].positionM;
    auto placeAt = [&](Receiver &rx, double distanceM) {
        const double bearing = uniform(rng, -kPi, kPi);
        rx.positionM = target + distanceM * unitVector(bearing);
        rx.headingDeg = radToDeg(wrapAngle(bearing + kPi + degToRad(uniform(rng, -15.0, 15.0))));
    };
    placeAt(c.scenario.receivers[0], uniform(rng, 2020.0, 2100.0));
    if (receivers > 1)
        placeAt(c.scenario.receivers[1], uniform(rng, 1200.0, 1800.0));
    return c;
}

inline std::unique_ptr<HeadingPolicy> makeEcmOrMii(const QString &policy, const Scenario &scenario, SolverKind solver)
{
    Scenario s = scenario;
    s.policy.solver = solver;
    const PolicySetup setup{s, 0};
    if (policy == QLatin1String("ecm"))
        return std::make_unique<EcmPolicy>(setup);
    return std::make_unique<MiiPolicy>(setup);
}

// The grid of MODEL.md 7.1/7.6 written out again: theta_prev + C (2k/(G-1) - 1), k = 0..G-1, the
// last dropped at C = 180 deg; standoff-breaking candidates dropped, the farthest heading if none.
inline std::vector<double> independentCandidates(const PolicyContext &c, int i, int G)
{
    const ReceiverKinematics &r = c.receivers[i];
    std::vector<double> out;
    if (r.maxTurnRad <= 0.0 || G == 1) {
        out.push_back(r.headingRad);
    } else {
        const bool full = r.maxTurnRad >= kPi - 1e-12;
        const double C = full ? kPi : r.maxTurnRad;
        for (int k = 0; k < (full ? G - 1 : G); ++k)
            out.push_back(r.headingRad + C * (2.0 * k / (G - 1) - 1.0));
    }
    if (c.standoffM > 0.0) {
        std::vector<double> kept;
        for (double h : out)
            if (c.standoffMargin(i, h) >= 0.0)
                kept.push_back(h);
        if (kept.empty())
            kept.push_back(c.farthestHeading(i));
        out = kept;
    }
    return out;
}

struct BruteForce {
    std::vector<double> headings;
    double best = kInfinity; // ECM: smallest cost; MII: largest (as the cost is)
    double tolerance = 0.0;  // kSameCost and, for MII, the rounding of log det at the best
    bool nearTie = false;    // another combination within kSameCost of the best
    std::vector<char> forms; // MII: the forms used
};

// The largest condition number of the targets' Phi at the given headings, scaled to a unit
// diagonal: what limits the accuracy of log det (diagonal scaling only shifts it).
inline double informationCondition(const PolicyContext &c, const std::vector<double> &headings)
{
    double worst = 1.0;
    for (int t = 0; t < c.targetCount(); ++t) {
        Mat4 phi = Mat4::Zero();
        for (int i = 0; i < c.receiverCount(); ++i)
            phi += c.receiverInformation(t, i, headings[i]);
        const Vec4 scale = phi.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
        const Eigen::SelfAdjointEigenSolver<Mat4> eigen(scale.asDiagonal() * phi * scale.asDiagonal());
        const Vec4 lambda = eigen.eigenvalues().cwiseAbs();
        worst = std::max(worst, lambda.maxCoeff() / std::max(lambda.minCoeff(), 1e-300));
    }
    return worst;
}

// Every combination in row-major order (first mobile receiver slowest), the first strict optimum.
inline BruteForce bruteForce(const PolicyContext &c, int G, bool ecm)
{
    const std::vector<int> mobile = c.mobileReceivers();
    std::vector<std::vector<double>> candidates;
    for (int i : mobile)
        candidates.push_back(independentCandidates(c, i, G));
    BruteForce result;
    result.forms = miiPriorForms(c);
    for (int attempt = 0; attempt < 2; ++attempt) {
        std::vector<double> values;
        std::vector<std::vector<double>> points;
        std::vector<std::size_t> index(mobile.size(), 0);
        for (;;) {
            std::vector<double> h = c.previousHeadings();
            for (std::size_t l = 0; l < mobile.size(); ++l)
                h[mobile[l]] = candidates[l][index[l]];
            values.push_back(ecm ? ecmCost(c, h) : miiCost(c, h, result.forms));
            points.push_back(h);
            int l = static_cast<int>(mobile.size()) - 1;
            while (l >= 0 && ++index[l] == candidates[l].size()) {
                index[l] = 0;
                --l;
            }
            if (l < 0)
                break;
        }
        std::size_t bestIndex = 0;
        bool found = false;
        for (std::size_t n = 0; n < values.size(); ++n) {
            const double v = ecm ? values[n] : -values[n];
            if (std::isfinite(v) && (!found || v < (ecm ? values[bestIndex] : -values[bestIndex]))) {
                bestIndex = n;
                found = true;
            }
        }
        if (!found && !ecm && attempt == 0) {
            result.forms.assign(c.targets.size(), 1); // every combination -inf: the prior form
            continue;
        }
        result.headings = points[bestIndex];
        result.best = values[bestIndex];
        const double same = kSameCost * std::max(1.0, std::abs(result.best));
        // MII's log det is evaluated to about eps cond(Phi) (scaled; a pair of channels can
        // give 1e9), so the grid's table sums and miiCost's sums, added in other orders, may rank
        // two combinations that close either way.
        result.tolerance = same;
        if (!ecm)
            result.tolerance += 16.0 * std::numeric_limits<double>::epsilon() * informationCondition(c, result.headings);
        for (std::size_t n = 0; n < values.size(); ++n)
            if (n != bestIndex && points[n] != points[bestIndex] && std::abs(values[n] - result.best) <= same)
                result.nearTie = true;
        break;
    }
    return result;
}

inline bool insideTurnBoxes(const PolicyContext &c, const std::vector<double> &h, QString *why)
{
    if (h.size() != c.receivers.size()) {
        *why = QStringLiteral("%1 headings for %2 receivers").arg(h.size()).arg(c.receivers.size());
        return false;
    }
    for (int i = 0; i < c.receiverCount(); ++i) {
        const ReceiverKinematics &r = c.receivers[i];
        if (!std::isfinite(h[i])) {
            *why = QStringLiteral("receiver %1: heading not finite").arg(i);
            return false;
        }
        if (!r.mobile && h[i] != r.headingRad) {
            *why = QStringLiteral("fixed receiver %1 changed heading").arg(i);
            return false;
        }
        if (std::abs(wrapAngle(h[i] - r.headingRad)) > r.maxTurnRad + 1e-12) {
            *why = QStringLiteral("receiver %1 turned %2 deg, limit %3")
                       .arg(i)
                       .arg(radToDeg(wrapAngle(h[i] - r.headingRad)))
                       .arg(radToDeg(r.maxTurnRad));
            return false;
        }
    }
    return true;
}

} // namespace msts::test
