#include "policy/RecedingHorizon.h"

#include "model/ZoneGeometry.h"
#include "radar/DelayDopplerModel.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>

namespace msts {
namespace {

// A penalty of 1 for a margin 100 m short: the costs (ln of a trace, ln det) move by O(1) over a
// plan, so a plan trades a few metres of violation for no information.
constexpr double kPenaltyPerM2 = 1e-4;
constexpr int kMaxEvaluations = 200; // per refined start
constexpr double kRelativeFTolerance = 1e-7;  // of ln J or ln det: far below a plan's differences
constexpr double kAbsoluteXToleranceRad = 1e-6;
constexpr int kRefinedStarts = 2;

double inner(const Mat4 &a, const Mat4 &b) { return a.cwiseProduct(b).sum(); }

// Where each receiver is along a plan: per look-ahead step h and receiver i.
struct Flight {
    std::vector<std::vector<double>> headingsRad;
    std::vector<std::vector<Vec2>> positionsM;
    std::vector<std::vector<Vec2>> velocitiesMps;
};

Flight fly(const HorizonProblem &problem, const std::vector<double> &u)
{
    const PolicyContext &c = *problem.context;
    const int N = c.receiverCount();
    const int H = problem.steps;
    Flight f;
    f.headingsRad.assign(H, std::vector<double>(N));
    f.positionsM.assign(H, std::vector<Vec2>(N));
    f.velocitiesMps.assign(H, std::vector<Vec2>(N, Vec2::Zero()));
    std::vector<int> freeIndex(N, -1);
    for (std::size_t k = 0; k < problem.freeReceivers.size(); ++k)
        freeIndex[problem.freeReceivers[k]] = static_cast<int>(k);
    for (int i = 0; i < N; ++i) {
        const ReceiverKinematics &r = c.receivers[i];
        double heading = r.headingRad;
        Vec2 position = r.positionM;
        for (int h = 0; h < H; ++h) {
            if (!r.mobile) {
                f.headingsRad[h][i] = r.headingRad;
                f.positionsM[h][i] = position;
                continue;
            }
            heading = freeIndex[i] >= 0 ? heading + u[freeIndex[i] * H + h] : problem.heldHeadingsRad[i];
            const Vec2 velocity = r.speedMps * unitVector(heading);
            position += c.stepS * velocity; // eq. (15), step by step
            f.headingsRad[h][i] = heading;
            f.positionsM[h][i] = position;
            f.velocitiesMps[h][i] = velocity;
        }
    }
    return f;
}

// Adds the horizon's constraint penalty at the flown positions, and its gradient with respect
// to each position (gPosition[h][i]).
double addPenalty(const HorizonProblem &problem, const Flight &f, std::vector<std::vector<Vec2>> *gPosition)
{
    const PolicyContext &c = *problem.context;
    const double rho = problem.penaltyPerM2;
    if (!(rho > 0.0))
        return 0.0;
    double penalty = 0.0;
    const auto charge = [&](double margin, int h, int i, const Vec2 &dMargin) {
        if (!(margin < 0.0))
            return;
        penalty += rho * margin * margin;
        if (gPosition)
            (*gPosition)[h][i] += 2.0 * rho * margin * dMargin;
    };
    const int N = c.receiverCount();
    std::vector<Vec4> targetsAt; // A^h x_k|k-1: the targets at step k + h as predicted
    for (const PredictedTarget &t : c.targets)
        targetsAt.push_back(t.x);
    for (int h = 0; h < problem.steps; ++h) {
        if (h > 0)
            for (Vec4 &x : targetsAt)
                x = c.A * x;
        for (int i = 0; i < N; ++i) {
            if (!c.receivers[i].mobile)
                continue;
            const Vec2 &r = f.positionsM[h][i];
            for (std::size_t t = 0; c.standoffM > 0.0 && t < targetsAt.size(); ++t) {
                const Vec2 offset = r - positionOf(targetsAt[t]);
                const double d = offset.norm();
                if (d > 0.0)
                    charge(d - c.standoffM, h, i, offset / d);
            }
            if (c.airspace) {
                Vec2 gradient;
                for (const Zone &zone : c.airspace->noFly) {
                    const double m = signedDistance(zone, r, &gradient);
                    charge(m, h, i, gradient);
                }
                if (c.airspace->keepIn) {
                    const double m = -signedDistance(*c.airspace->keepIn, r, &gradient);
                    charge(m, h, i, -gradient);
                }
            }
            const double s = c.minSeparationM();
            if (s > 0.0)
                for (int j = 0; j < i; ++j) {
                    if (!c.receivers[j].mobile)
                        continue;
                    const Vec2 offset = r - f.positionsM[h][j];
                    const double d = offset.norm();
                    if (!(d > 0.0) || d >= s)
                        continue;
                    penalty += rho * (d - s) * (d - s);
                    if (gPosition) {
                        (*gPosition)[h][i] += 2.0 * rho * (d - s) * offset / d;
                        (*gPosition)[h][j] -= 2.0 * rho * (d - s) * offset / d;
                    }
                }
        }
    }
    return penalty;
}

} // namespace

HorizonProblem makeHorizonProblem(const PolicyContext &context, HorizonObjective objective, int steps)
{
    const HeadingProblem greedy = makeHeadingProblem(context);
    HorizonProblem problem;
    problem.context = &context;
    problem.objective = objective;
    problem.steps = std::max(1, steps);
    problem.freeReceivers = greedy.freeReceivers;
    problem.heldHeadingsRad = greedy.heldHeadingsRad;
    problem.penaltyPerM2 = context.constrained() || context.minSeparationM() > 0.0 ? kPenaltyPerM2 : 0.0;
    return problem;
}

HorizonPath horizonPath(const HorizonProblem &problem, const std::vector<double> &u)
{
    Flight f = fly(problem, u);
    return {std::move(f.headingsRad), std::move(f.positionsM)};
}

double horizonCost(const HorizonProblem &problem, const std::vector<double> &u, std::vector<double> *gradient)
{
    const PolicyContext &c = *problem.context;
    const int N = c.receiverCount();
    const int M = c.transmitterCount();
    const int H = problem.steps;
    const Flight f = fly(problem, u);
    const Mat4 W = c.ecmWeights.asDiagonal();

    // Forward: per target the recursion, kept for the backward sweep.
    struct Recursion {
        std::vector<Vec4> x;       // A^h x_k|k-1
        std::vector<Mat4> Minv, P; // M_h^-1, P_h
        Mat4 Mlast = Mat4::Zero(); // M_H
        double logDetY = 0.0;      // ln det Y_H-1
    };
    std::vector<Recursion> recursions(c.targets.size());
    double ecmSum = 0.0;
    double miiSum = 0.0;
    const auto geometryAt = [&](int h, int j, int i) {
        const TransmitterKinematics &tx = c.transmitters[j];
        return ChannelGeometry{tx.positionM + h * c.stepS * tx.velocityMps, tx.velocityMps, f.positionsM[h][i],
                               f.velocitiesMps[h][i]};
    };
    for (int t = 0; t < c.targetCount(); ++t) {
        Recursion &rec = recursions[t];
        Vec4 x = c.targets[t].x;
        Mat4 Mh = c.targets[t].P;
        Mat4 Minv = c.targets[t].information;
        for (int h = 0; h < H; ++h) {
            Mat4 phi = Mat4::Zero();
            for (int i = 0; i < N; ++i)
                for (int j = 0; j < M; ++j)
                    addChannelInformation(c.channelRadar(t, j, i), x, geometryAt(h, j, i), phi);
            if (h > 0)
                Minv = Mh.inverse();
            const Mat4 Y = Minv + phi;
            const Eigen::LLT<Mat4> llt(Y);
            if (llt.info() != Eigen::Success) { // not from a positive-definite M
                if (gradient)
                    gradient->assign(u.size(), 0.0);
                return std::numeric_limits<double>::infinity();
            }
            const Mat4 P = llt.solve(Mat4::Identity());
            rec.x.push_back(x);
            rec.Minv.push_back(Minv);
            rec.P.push_back(P);
            Mh = c.A * P * c.A.transpose() + c.Q;
            Mh = 0.5 * (Mh + Mh.transpose());
            if (h == H - 1) {
                rec.Mlast = Mh;
                rec.logDetY = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
            }
            x = c.A * x;
        }
        ecmSum += c.targets[t].weight * (W * rec.Mlast).trace();
        miiSum += c.targets[t].weight * rec.logDetY;
    }
    const bool ecm = problem.objective == HorizonObjective::Ecm;
    // d cost / d r_i,k+h, and d cost / d theta_i,k+h through the velocity v_i,k+h alone.
    std::vector<std::vector<Vec2>> gPosition;
    std::vector<std::vector<double>> gTurn;
    if (gradient) {
        gPosition.assign(H, std::vector<Vec2>(N, Vec2::Zero()));
        gTurn.assign(H, std::vector<double>(N, 0.0));
    }
    double cost = ecm ? std::log(ecmSum) : -miiSum;
    cost += addPenalty(problem, f, gradient ? &gPosition : nullptr);
    if (!gradient)
        return cost;

    // Backward (adjoint) sweep per target: G = d cost / d Phi_h, then through each channel to the
    // receivers' positions and velocities.
    for (int t = 0; t < c.targetCount(); ++t) {
        const Recursion &rec = recursions[t];
        const double w = c.targets[t].weight;
        Mat4 gM = Mat4::Zero();
        std::vector<Mat4> gPhi(H);
        for (int h = H - 1; h >= 0; --h) {
            Mat4 gY;
            if (h == H - 1 && !ecm) {
                gY = -w * rec.P[h]; // d(-w ln det Y) = -w tr(Y^-1 dY)
            } else {
                if (h == H - 1)
                    gM = (w / ecmSum) * W; // d ln(sum w tr(W M_H))
                const Mat4 gP = c.A.transpose() * gM * c.A;
                gY = -rec.P[h] * gP * rec.P[h];
            }
            gPhi[h] = gY;
            gM = -rec.Minv[h] * gY * rec.Minv[h];
        }
        for (int h = 0; h < H; ++h)
            for (int i = 0; i < N; ++i) {
                if (!c.receivers[i].mobile)
                    continue;
                for (int j = 0; j < M; ++j) {
                    const ChannelRadar &radar = c.channelRadar(t, j, i);
                    const ChannelGeometry geometry = geometryAt(h, j, i);
                    const ChannelEvaluation ch = evaluateChannel(radar, rec.x[h], geometry);
                    if (!ch.usable)
                        continue;
                    const auto along = [&](const Vec2 &dPosition, const Vec2 &dVelocity) {
                        const ChannelSensitivity s =
                            channelSensitivity(radar, rec.x[h], geometry, ch, dPosition, dVelocity);
                        return inner(gPhi[h], channelInformationDerivative(ch, s));
                    };
                    gPosition[h][i] += Vec2(along(Vec2::UnitX(), Vec2::Zero()), along(Vec2::UnitY(), Vec2::Zero()));
                    // The speed is fixed: the velocity turns with theta_h, d v / d theta = V [-sin, cos].
                    const double theta = f.headingsRad[h][i];
                    gTurn[h][i] += along(Vec2::Zero(), c.receivers[i].speedMps * Vec2(-std::sin(theta), std::cos(theta)));
                }
            }
    }
    // To the increments: theta_h moves v_h (V [-sin, cos]) and every position from h on
    // (V dt [-sin, cos]); u_l moves every theta_h with h >= l.
    gradient->assign(u.size(), 0.0);
    for (std::size_t k = 0; k < problem.freeReceivers.size(); ++k) {
        const int i = problem.freeReceivers[k];
        const double V = c.receivers[i].speedMps;
        Vec2 laterPositions = Vec2::Zero();
        double laterHeadings = 0.0;
        for (int h = H - 1; h >= 0; --h) {
            laterPositions += gPosition[h][i];
            const double theta = f.headingsRad[h][i];
            const Vec2 perpendicular(-std::sin(theta), std::cos(theta));
            laterHeadings += gTurn[h][i] + V * c.stepS * perpendicular.dot(laterPositions);
            (*gradient)[k * H + h] = laterHeadings;
        }
    }
    return cost;
}

std::vector<double> HorizonPlanner::decide(const PolicyContext &context, const std::vector<double> &greedyHeadingsRad)
{
    const HorizonProblem problem = makeHorizonProblem(context, m_objective, m_steps);
    const int H = problem.steps;
    const std::size_t F = problem.freeReceivers.size();
    const std::size_t n = F * H;
    std::vector<double> lower(n), upper(n);
    for (std::size_t k = 0; k < F; ++k)
        for (int h = 0; h < H; ++h) {
            const double C = context.receivers[problem.freeReceivers[k]].maxTurnRad;
            lower[k * H + h] = -C;
            upper[k * H + h] = C;
        }

    // The starts (MODEL.md 7.7).
    std::vector<std::vector<double>> starts;
    if (m_previousFree == problem.freeReceivers && m_previousPlan.size() == n && n > 0) {
        std::vector<double> shifted(n);
        for (std::size_t k = 0; k < F; ++k)
            for (int h = 0; h < H; ++h)
                shifted[k * H + h] = m_previousPlan[k * H + std::min(h + 1, H - 1)];
        starts.push_back(std::move(shifted));
    }
    starts.emplace_back(n, 0.0);
    {
        std::vector<double> greedy(n, 0.0);
        for (std::size_t k = 0; k < F; ++k) {
            const int i = problem.freeReceivers[k];
            greedy[k * H] = wrapAngle(greedyHeadingsRad[i] - context.receivers[i].headingRad);
        }
        starts.push_back(std::move(greedy));
    }
    starts.push_back(upper);
    starts.push_back(lower);
    for (std::vector<double> &s : starts)
        for (std::size_t v = 0; v < n; ++v)
            s[v] = std::isfinite(s[v]) ? std::clamp(s[v], lower[v], upper[v]) : 0.0;

    std::vector<double> scores;
    for (const std::vector<double> &s : starts) {
        const double value = horizonCost(problem, s);
        scores.push_back(std::isfinite(value) ? value : std::numeric_limits<double>::infinity());
    }
    std::vector<std::size_t> order(starts.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scores[a] < scores[b]; });
    std::vector<double> best = starts[order.front()];
    double bestValue = scores[order.front()];

    struct Data {
        const HorizonProblem *problem;
    } data{&problem};
    const auto objective = [](unsigned size, const double *x, double *grad, void *raw) {
        const Data &d = *static_cast<const Data *>(raw);
        const std::vector<double> u(x, x + size);
        std::vector<double> g;
        const double value = horizonCost(*d.problem, u, grad ? &g : nullptr);
        if (grad) {
            if (std::isfinite(value))
                std::copy(g.begin(), g.end(), grad);
            else
                std::fill(grad, grad + size, 0.0); // never a NaN gradient into L-BFGS
        }
        return std::isfinite(value) ? value : std::numeric_limits<double>::max();
    };
    for (int r = 0; r < kRefinedStarts && r < static_cast<int>(order.size()) && n > 0; ++r) {
        std::vector<double> x = starts[order[r]];
        try {
            nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(n));
            opt.set_lower_bounds(lower);
            opt.set_upper_bounds(upper);
            opt.set_min_objective(objective, &data);
            opt.set_ftol_rel(kRelativeFTolerance);
            opt.set_xtol_abs(kAbsoluteXToleranceRad);
            opt.set_maxeval(kMaxEvaluations);
            double value = 0.0;
            opt.optimize(x, value);
        } catch (const std::exception &) {
            // Roundoff-limited stops leave NLopt's best point in x; it is scored below.
        }
        for (std::size_t v = 0; v < n; ++v)
            x[v] = std::isfinite(x[v]) ? std::clamp(x[v], lower[v], upper[v]) : 0.0;
        const double value = horizonCost(problem, x);
        if (value < bestValue) {
            bestValue = value;
            best = std::move(x);
        }
    }
    m_previousFree = problem.freeReceivers;
    m_previousPlan = best;
    const HorizonPath path = horizonPath(problem, best);
    m_plannedPositionsM = path.positionsM;

    // The first step, applied only when exactly feasible.
    std::vector<double> headings = greedyHeadingsRad;
    for (std::size_t k = 0; k < F; ++k)
        headings[problem.freeReceivers[k]] = path.headingsRad.front()[problem.freeReceivers[k]];
    bool feasible = true;
    for (std::size_t k = 0; k < F && feasible; ++k) {
        const int i = problem.freeReceivers[k];
        feasible = !context.constrained() || context.headingFeasible(i, headings[i]);
    }
    if (feasible && !context.separated(headings))
        feasible = false;
    return feasible ? headings : greedyHeadingsRad;
}

} // namespace msts
