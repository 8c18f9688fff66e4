#include "policy/HeadingQuasiNewton.h"

#include "model/ZoneGeometry.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

namespace msts {
namespace {

constexpr int kCoarseGridBudget = 4096; // combinations of the coarse start grid
constexpr int kMaxEvaluations = 200;
constexpr double kRelativeXTolerance = 1e-6;
constexpr double kAbsoluteXToleranceRad = 1e-9;

struct ObjectiveData {
    const HeadingCost *cost = nullptr;
    const HeadingProblem *problem = nullptr;
    std::vector<double> headings; // full vector, the held receivers at their held headings
    std::vector<double> gradient;
};

double objective(const std::vector<double> &x, std::vector<double> &grad, void *data)
{
    auto *d = static_cast<ObjectiveData *>(data);
    const std::vector<int> &free = d->problem->freeReceivers;
    for (std::size_t k = 0; k < free.size(); ++k)
        d->headings[free[k]] = x[k];
    const double value = (*d->cost)(d->headings, grad.empty() ? nullptr : &d->gradient);
    if (!std::isfinite(value)) {
        std::fill(grad.begin(), grad.end(), 0.0);
        return HUGE_VAL;
    }
    for (std::size_t k = 0; k < grad.size(); ++k) {
        const double g = d->gradient[free[k]];
        grad[k] = std::isfinite(g) ? g : 0.0;
    }
    return value;
}

struct ConstraintData {
    const PolicyContext *context = nullptr;
    int receiver = 0;
    std::size_t variable = 0;
};

// -standoffMargin(i, theta_i) <= 0 (MODEL.md 7.6).
double standoffConstraint(const std::vector<double> &x, std::vector<double> &grad, void *data)
{
    const auto *d = static_cast<const ConstraintData *>(data);
    double dMargin = 0.0;
    const double margin = d->context->standoffMargin(d->receiver, x[d->variable], &dMargin);
    if (!grad.empty()) {
        std::fill(grad.begin(), grad.end(), 0.0);
        grad[d->variable] = -dMargin;
    }
    return -margin;
}

// Zone z (an index into the receiver's nearby zones; the keep-in area last) of receiver i: its
// step's end keeps a signed distance >= 0 (outside a no-fly zone, inside the keep-in area).
struct ZoneConstraintData {
    const PolicyContext *context = nullptr;
    int receiver = 0;
    std::size_t variable = 0;
    const Zone *zone = nullptr;
    double sign = 1.0; // +1 no-fly, -1 keep-in
};

double zoneConstraint(const std::vector<double> &x, std::vector<double> &grad, void *data)
{
    const auto *d = static_cast<const ZoneConstraintData *>(data);
    double dTheta = 0.0;
    const double value = zoneStepConstraint(*d->context, d->receiver, *d->zone, d->sign, x[d->variable], &dTheta);
    if (!grad.empty()) {
        std::fill(grad.begin(), grad.end(), 0.0);
        grad[d->variable] = dTheta;
    }
    return value;
}

// The separation of free receivers i and j: |r_i,k - r_j,k| >= s.
struct SeparationConstraintData {
    const PolicyContext *context = nullptr;
    int receivers[2] = {0, 0};
    std::size_t variables[2] = {0, 0};
};

double separationConstraint(const std::vector<double> &x, std::vector<double> &grad, void *data)
{
    const auto *d = static_cast<const SeparationConstraintData *>(data);
    double dFirst = 0.0;
    double dSecond = 0.0;
    const double value = separationStepConstraint(*d->context, d->receivers[0], d->receivers[1], x[d->variables[0]],
                                                  x[d->variables[1]], &dFirst, &dSecond);
    if (!grad.empty()) {
        std::fill(grad.begin(), grad.end(), 0.0);
        grad[d->variables[0]] = dFirst;
        grad[d->variables[1]] = dSecond;
    }
    return value;
}

// Moves a heading that is not feasible (the standoff, the zones) to the nearest point of the
// feasible intervals, just inside; false if that is not feasible either.
bool projectOntoFeasible(const PolicyContext &context, int receiver, double &headingRad)
{
    if (!context.constrained() || context.headingFeasible(receiver, headingRad))
        return true;
    const std::vector<HeadingInterval> intervals = context.feasibleIntervals(receiver);
    double bestDistance = std::numeric_limits<double>::infinity();
    double best = headingRad;
    const HeadingInterval *bestInterval = nullptr;
    for (const HeadingInterval &a : intervals) {
        const double nudge = std::min(1e-9, 0.5 * (a.hiRad - a.loRad));
        const double candidate = std::clamp(headingRad, a.loRad + nudge, a.hiRad - nudge);
        const double distance = std::abs(candidate - headingRad);
        if (distance < bestDistance) {
            bestDistance = distance;
            best = candidate;
            bestInterval = &a;
        }
    }
    if (!bestInterval)
        return false;
    if (context.headingFeasible(receiver, best)) {
        headingRad = best;
        return true;
    }
    const double middle = 0.5 * (bestInterval->loRad + bestInterval->hiRad);
    if (context.headingFeasible(receiver, middle)) {
        headingRad = middle;
        return true;
    }
    return false;
}

} // namespace

double zoneStepConstraint(const PolicyContext &context, int receiver, const Zone &zone, double sign, double headingRad,
                          double *dTheta)
{
    const ReceiverKinematics &r = context.receivers[receiver];
    const double length = context.stepS * r.speedMps;
    Vec2 gradient;
    const double margin = sign * signedDistance(zone, r.positionM + length * unitVector(headingRad), &gradient);
    if (dTheta)
        *dTheta = -sign * gradient.dot(length * Vec2(-std::sin(headingRad), std::cos(headingRad)));
    return -margin;
}

double separationStepConstraint(const PolicyContext &context, int first, int second, double firstHeadingRad,
                                double secondHeadingRad, double *dFirst, double *dSecond)
{
    Vec2 end[2];
    Vec2 dEnd[2];
    const int ids[2] = {first, second};
    const double headings[2] = {firstHeadingRad, secondHeadingRad};
    for (int k = 0; k < 2; ++k) {
        const ReceiverKinematics &r = context.receivers[ids[k]];
        const double length = context.stepS * r.speedMps;
        end[k] = r.positionM + length * unitVector(headings[k]);
        dEnd[k] = length * Vec2(-std::sin(headings[k]), std::cos(headings[k]));
    }
    const Vec2 offset = end[0] - end[1];
    const double distance = offset.norm();
    const Vec2 unit = distance > 0.0 ? Vec2(offset / distance) : Vec2(1.0, 0.0);
    if (dFirst)
        *dFirst = -unit.dot(dEnd[0]);
    if (dSecond)
        *dSecond = unit.dot(dEnd[1]);
    return context.minSeparationM() - distance;
}

HeadingProblem makeHeadingProblem(const PolicyContext &context)
{
    HeadingProblem problem;
    problem.heldHeadingsRad = context.previousHeadings();
    for (int i : context.mobileReceivers()) {
        if (!(context.receivers[i].maxTurnRad > 0.0))
            continue;
        if (context.constrained() && context.feasibleIntervals(i).empty()) {
            problem.heldHeadingsRad[i] = context.farthestHeading(i); // MODEL.md 7.6, 11.2: the fallback
            continue;
        }
        problem.freeReceivers.push_back(i);
    }
    return problem;
}

int coarseGridPoints(int freeReceivers, int maxPoints)
{
    const int cap = std::max(3, maxPoints);
    if (freeReceivers <= 0)
        return cap;
    auto fits = [freeReceivers](long long g) {
        long long n = 1;
        for (int r = 0; r < freeReceivers; ++r) {
            n *= g;
            if (n > kCoarseGridBudget)
                return false;
        }
        return true;
    };
    if (!fits(3))
        return 0;
    int g = 3;
    while (g < cap && fits(g + 1))
        ++g;
    return g;
}

HeadingGrid makeCoarseGrid(const PolicyContext &context, const HeadingProblem &problem, int pointsPerReceiver)
{
    HeadingGrid grid;
    std::vector<char> free(context.receivers.size(), 0);
    for (int i : problem.freeReceivers)
        free[i] = 1;
    for (int i : context.mobileReceivers()) {
        grid.receivers.push_back(i);
        if (!free[i]) {
            grid.candidates.push_back({problem.heldHeadingsRad[i]});
            continue;
        }
        std::vector<double> candidates;
        const NearbyZones near = context.zonesNear(i);
        for (double h : turnBoxHeadings(context, i, pointsPerReceiver))
            if (context.keepsStandoff(i, h) && context.stepClearOfZones(i, h, near))
                candidates.push_back(h);
        if (context.constrained())
            for (const HeadingInterval &a : context.feasibleIntervals(i))
                candidates.push_back(0.5 * (a.loRad + a.hiRad));
        if (candidates.empty())
            candidates.push_back(problem.heldHeadingsRad[i]);
        grid.candidates.push_back(std::move(candidates));
    }
    return grid;
}

std::vector<double> coordinateCoarsePass(const PolicyContext &context, const HeadingProblem &problem,
                                         const InformationCost &cost, const std::vector<double> &start,
                                         int pointsPerReceiver, bool *finite)
{
    const HeadingGrid grid = makeCoarseGrid(context, problem, pointsPerReceiver);
    const int N = context.receiverCount();
    const int T = context.targetCount();
    std::vector<double> headings = start;
    for (std::size_t l = 0; l < grid.receivers.size(); ++l)
        headings[grid.receivers[l]] = grid.candidates[l].front();
    // Phi_t,i of every receiver at its current heading, and of every grid receiver's candidates.
    std::vector<Mat4> current(static_cast<std::size_t>(N) * T);
    for (int i = 0; i < N; ++i)
        for (int t = 0; t < T; ++t)
            current[i * T + t] = context.receiverInformation(t, i, headings[i]);
    std::vector<std::vector<Mat4>> candidateInformation(grid.receivers.size());
    for (std::size_t l = 0; l < grid.receivers.size(); ++l) {
        if (grid.candidates[l].size() == 1)
            continue;
        for (double h : grid.candidates[l])
            for (int t = 0; t < T; ++t)
                candidateInformation[l].push_back(context.receiverInformation(t, grid.receivers[l], h));
    }
    std::vector<Mat4> others(T), phi(T);
    bool anyFinite = false;
    for (int sweep = 0; sweep < 2; ++sweep) {
        for (std::size_t l = 0; l < grid.receivers.size(); ++l) {
            const std::vector<double> &candidates = grid.candidates[l];
            if (candidates.size() == 1)
                continue;
            // The receiver's current heading is one of its candidates after the first sweep, so a
            // sweep never makes the cost worse.
            const int i = grid.receivers[l];
            for (int t = 0; t < T; ++t) {
                others[t].setZero();
                for (int j = 0; j < N; ++j)
                    if (j != i)
                        others[t] += current[j * T + t];
            }
            double best = std::numeric_limits<double>::infinity();
            std::size_t bestCandidate = 0;
            for (std::size_t c = 0; c < candidates.size(); ++c) {
                for (int t = 0; t < T; ++t)
                    phi[t] = others[t] + candidateInformation[l][c * T + t];
                const double value = cost(phi);
                if (value < best) {
                    best = value;
                    bestCandidate = c;
                }
            }
            headings[i] = candidates[bestCandidate];
            for (int t = 0; t < T; ++t)
                current[i * T + t] = candidateInformation[l][bestCandidate * T + t];
            anyFinite = anyFinite || std::isfinite(best);
        }
    }
    if (finite)
        *finite = anyFinite;
    return headings;
}

std::vector<double> quasiNewtonHeadings(const PolicyContext &context, const HeadingProblem &problem,
                                        const HeadingCost &cost, const std::vector<std::vector<double>> &starts)
{
    const std::vector<int> &free = problem.freeReceivers;
    const std::size_t n = free.size();
    std::vector<double> lower(n), upper(n);
    for (std::size_t k = 0; k < n; ++k) {
        const HeadingInterval box = context.turnBox(free[k]);
        lower[k] = box.loRad;
        upper[k] = box.hiRad;
    }

    std::vector<double> best = problem.heldHeadingsRad;
    double bestValue = std::numeric_limits<double>::infinity();
    bool haveBest = false;
    // Accepts a point (the free receivers' headings) if it is finite, inside the boxes (after
    // clamping) and keeps the standoff (after projection), and keeps it if it is the best so far.
    auto consider = [&](const std::vector<double> &x) {
        std::vector<double> headings = problem.heldHeadingsRad;
        for (std::size_t k = 0; k < n; ++k) {
            if (!std::isfinite(x[k]))
                return;
            double h = std::clamp(x[k], lower[k], upper[k]);
            if (!projectOntoFeasible(context, free[k], h))
                return;
            headings[free[k]] = h;
        }
        if (!context.separated(headings))
            return;
        double value = cost(headings, nullptr);
        if (!std::isfinite(value))
            value = std::numeric_limits<double>::infinity(); // valid, but any finite cost beats it
        if (!haveBest || value < bestValue) {
            best = headings;
            bestValue = value;
            haveBest = true;
        }
    };

    if (n == 0)
        return best;
    const bool standoff = context.standoffM > 0.0;
    std::vector<ConstraintData> constraints(n);
    for (std::size_t k = 0; k < n; ++k)
        constraints[k] = {&context, free[k], k};
    // The airspace (MODEL.md 11.2): each nearby zone's signed distance at the step's end, and the
    // separation of every pair of free receivers; exactness comes from consider().
    std::vector<ZoneConstraintData> zoneConstraints;
    for (std::size_t k = 0; k < n; ++k) {
        const NearbyZones near = context.zonesNear(free[k]);
        for (const Zone *zone : near.noFly)
            zoneConstraints.push_back({&context, free[k], k, zone, 1.0});
        if (near.keepIn)
            zoneConstraints.push_back({&context, free[k], k, near.keepIn, -1.0});
    }
    std::vector<SeparationConstraintData> separationConstraints;
    if (context.minSeparationM() > 0.0)
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b < a; ++b)
                separationConstraints.push_back({&context, {free[a], free[b]}, {a, b}});
    const bool constrained = standoff || !zoneConstraints.empty() || !separationConstraints.empty();

    for (const std::vector<double> &start : starts) {
        std::vector<double> x(n);
        for (std::size_t k = 0; k < n; ++k)
            x[k] = std::isfinite(start[free[k]]) ? std::clamp(start[free[k]], lower[k], upper[k])
                                                 : problem.heldHeadingsRad[free[k]];
        consider(x);

        ObjectiveData data{&cost, &problem, problem.heldHeadingsRad, std::vector<double>(context.receivers.size())};
        try {
            nlopt::opt opt(constrained ? nlopt::LD_SLSQP : nlopt::LD_LBFGS, static_cast<unsigned>(n));
            opt.set_lower_bounds(lower);
            opt.set_upper_bounds(upper);
            opt.set_min_objective(objective, &data);
            if (standoff)
                for (ConstraintData &c : constraints)
                    opt.add_inequality_constraint(standoffConstraint, &c, kBoundaryToleranceM);
            for (ZoneConstraintData &c : zoneConstraints)
                opt.add_inequality_constraint(zoneConstraint, &c, kBoundaryToleranceM);
            for (SeparationConstraintData &c : separationConstraints)
                opt.add_inequality_constraint(separationConstraint, &c, kBoundaryToleranceM);
            opt.set_xtol_rel(kRelativeXTolerance);
            opt.set_xtol_abs(kAbsoluteXToleranceRad);
            opt.set_maxeval(kMaxEvaluations);
            double value = 0.0;
            opt.optimize(x, value);
        } catch (const std::exception &) {
            // Roundoff-limited and forced stops still leave NLopt's best point in x; anything
            // else leaves a point that consider() rejects or that loses to the start.
        }
        consider(x);
    }
    if (!haveBest && context.minSeparationM() > 0.0) // no separated point: as far apart as the rest allows
        best = context.farthestHeadings(free, best);
    return best;
}

} // namespace msts
