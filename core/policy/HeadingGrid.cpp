#include "policy/HeadingGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msts {
namespace {

// Entries of a packed symmetric matrix, named by row and column.
enum Packed : int { P00, P01, P02, P03, P11, P12, P13, P22, P23, P33 };

inline void addPacked(SymmetricPacked4 &out, const SymmetricPacked4 &a, const SymmetricPacked4 &b)
{
    for (int n = 0; n < 10; ++n)
        out[n] = a[n] + b[n];
}

inline double traceTimesInverseInline(const SymmetricPacked4 &c, const SymmetricPacked4 &b)
{
    const double a00 = b[P00], a01 = b[P01], a02 = b[P02], a03 = b[P03];
    const double a11 = b[P11], a12 = b[P12], a13 = b[P13];
    const double a22 = b[P22], a23 = b[P23], a33 = b[P33];
    const LaplaceMinors n(b);
    const double det = n.determinant();
    // The upper triangle of the adjugate (det B times B^-1).
    const double i00 = a11 * n.c5 - a12 * n.c4 + a13 * n.c3;
    const double i01 = -a01 * n.c5 + a02 * n.c4 - a03 * n.c3;
    const double i02 = a13 * n.s5 - a23 * n.s4 + a33 * n.s3;
    const double i03 = -a12 * n.s5 + a22 * n.s4 - a23 * n.s3;
    const double i11 = a00 * n.c5 - a02 * n.c2 + a03 * n.c1;
    const double i12 = -a03 * n.s5 + a23 * n.s2 - a33 * n.s1;
    const double i13 = a02 * n.s5 - a22 * n.s2 + a23 * n.s1;
    const double i22 = a03 * n.s4 - a13 * n.s2 + a33 * n.s0;
    const double i23 = -a02 * n.s4 + a12 * n.s2 - a23 * n.s0;
    const double i33 = a02 * n.s3 - a12 * n.s1 + a22 * n.s0;
    const double diagonal = c[P00] * i00 + c[P11] * i11 + c[P22] * i22 + c[P33] * i33;
    const double offDiagonal
        = c[P01] * i01 + c[P02] * i02 + c[P03] * i03 + c[P12] * i12 + c[P13] * i13 + c[P23] * i23;
    return (diagonal + 2.0 * offDiagonal) / det;
}

// The tables of one search: per target the constant part of the summed matrix, and per level
// (an entry of HeadingGrid::receivers) and candidate the receiver's Phi_i for every target. All
// of a target's matrices are scaled by the same diagonal D_t (M -> D M D), chosen so that a typical
// summed matrix has a unit diagonal: Phi's entries span 1e-3 (position) to 1e8 (velocity), and the
// division-free determinant and adjugate lose digits on such a spread, not on a well-scaled one.
// det(D M D) = det(D)^2 det M is a constant factor per target, and tr(C B^-1) = tr(DCD (DBD)^-1).
struct GridTables {
    int targets = 0;
    std::vector<Vec4> scale;                           // [t]: the diagonal of D_t
    std::vector<SymmetricPacked4> constant;            // [t]
    std::vector<std::vector<SymmetricPacked4>> levels; // [l][k * targets + t]
};

constexpr int kPackedRow[10] = {0, 0, 0, 0, 1, 1, 1, 2, 2, 3};
constexpr int kPackedColumn[10] = {0, 1, 2, 3, 1, 2, 3, 2, 3, 3};

SymmetricPacked4 scaledPacked(const Mat4 &m, const Vec4 &d)
{
    SymmetricPacked4 p;
    for (int n = 0; n < 10; ++n)
        p[n] = m(kPackedRow[n], kPackedColumn[n]) * d(kPackedRow[n]) * d(kPackedColumn[n]);
    return p;
}

// constant_t = sum of Phi_i over the receivers the grid does not vary (at their previous
// headings), plus P_t^-1 where withPrior[t] is set.
GridTables makeTables(const PolicyContext &context, const HeadingGrid &grid, const std::vector<char> &withPrior)
{
    GridTables tables;
    const int T = context.targetCount();
    const std::size_t L = grid.receivers.size();
    tables.targets = T;
    std::vector<char> varied(context.receivers.size(), 0);
    for (int i : grid.receivers)
        varied[i] = 1;
    std::vector<Mat4> constant(T);
    std::vector<std::vector<Mat4>> levels(L);
    for (int t = 0; t < T; ++t) {
        constant[t] = withPrior[t] ? context.targets[t].information : Mat4::Zero();
        for (int i = 0; i < context.receiverCount(); ++i)
            if (!varied[i])
                constant[t] += context.receiverInformation(t, i, context.receivers[i].headingRad);
    }
    for (std::size_t l = 0; l < L; ++l) {
        const std::vector<double> &candidates = grid.candidates[l];
        levels[l].resize(candidates.size() * T);
        for (std::size_t k = 0; k < candidates.size(); ++k)
            for (int t = 0; t < T; ++t)
                levels[l][k * T + t] = context.receiverInformation(t, grid.receivers[l], candidates[k]);
    }
    // D_t from the combination of every level's middle candidate.
    tables.scale.resize(T);
    for (int t = 0; t < T; ++t) {
        Mat4 typical = constant[t];
        for (std::size_t l = 0; l < L; ++l)
            typical += levels[l][(grid.candidates[l].size() / 2) * T + t];
        for (int r = 0; r < 4; ++r) {
            const double diagonal = typical(r, r);
            tables.scale[t](r) = diagonal > 0.0 && std::isfinite(diagonal) ? 1.0 / std::sqrt(diagonal) : 1.0;
        }
    }
    tables.constant.resize(T);
    for (int t = 0; t < T; ++t)
        tables.constant[t] = scaledPacked(constant[t], tables.scale[t]);
    tables.levels.resize(L);
    for (std::size_t l = 0; l < L; ++l) {
        tables.levels[l].resize(levels[l].size());
        for (std::size_t n = 0; n < levels[l].size(); ++n)
            tables.levels[l][n] = scaledPacked(levels[l][n], tables.scale[n % T]);
    }
    return tables;
}

// Enumerates every combination in row-major order and keeps the first with the largest score.
// score(prefix, last) gets, per target, the summed matrix of every level but the last (prefix[t])
// and the last level's candidate (last[t]; nullptr when no receiver varies). A score must exceed
// floorScore to count (NaN never does), and a combination that would become the best must pass
// confirm(prefix, last) too.
template <typename Score, typename Confirm>
GridSearchResult enumerateGrid(const PolicyContext &context, const HeadingGrid &grid, const GridTables &tables,
                               double floorScore, Score score, Confirm confirm)
{
    GridSearchResult result;
    result.headingsRad = context.previousHeadings();
    const int T = tables.targets;
    const int L = static_cast<int>(grid.receivers.size());
    if (L == 0) {
        result.finite = score(tables.constant.data(), nullptr) > floorScore && confirm(tables.constant.data(), nullptr);
        return result;
    }
    std::vector<int> sizes(L);
    for (int l = 0; l < L; ++l)
        sizes[l] = static_cast<int>(grid.candidates[l].size());

    // prefix[l * T + t] = constant_t + sum over levels m < l of the level's current candidate.
    std::vector<SymmetricPacked4> prefix(static_cast<std::size_t>(L) * T);
    std::vector<int> index(L, 0);
    std::vector<int> bestIndex(L, 0);
    for (int t = 0; t < T; ++t)
        prefix[t] = tables.constant[t];
    for (int l = 1; l < L; ++l)
        for (int t = 0; t < T; ++t)
            addPacked(prefix[l * T + t], prefix[(l - 1) * T + t], tables.levels[l - 1][t]);

    // Separation (MODEL.md 11.2): a combination counts only when every pair of the varied
    // receivers' step ends is far enough apart; checked for a would-be best only.
    const double separation = context.minSeparationM();
    std::vector<std::vector<ReceiverKinematics>> ends;
    if (separation > 0.0 && L >= 2)
        for (int l = 0; l < L; ++l) {
            ends.emplace_back();
            for (double h : grid.candidates[l])
                ends.back().push_back(context.receiverAt(grid.receivers[l], h));
        }
    const auto separatedAt = [&](int last) {
        if (ends.empty())
            return true;
        for (int l = 0; l < L; ++l)
            for (int m = 0; m < l; ++m)
                if (!context.canSeparate(ends[l][l == L - 1 ? last : index[l]], ends[m][index[m]]))
                    return false;
        return true;
    };

    double best = floorScore;
    bool found = false;
    bool scored = false; // some combination had a score above the floor (separated or not)
    const int lastCount = sizes[L - 1];
    const SymmetricPacked4 *lastLevel = tables.levels[L - 1].data();
    for (;;) {
        const SymmetricPacked4 *outer = &prefix[static_cast<std::size_t>(L - 1) * T];
        for (int b = 0; b < lastCount; ++b) {
            const SymmetricPacked4 *last = lastLevel + static_cast<std::size_t>(b) * T;
            const double s = score(outer, last);
            scored = scored || s > floorScore;
            if (s > best && separatedAt(b) && confirm(outer, last)) {
                best = s;
                found = true;
                bestIndex = index;
                bestIndex[L - 1] = b;
            }
        }
        // Advance the outer levels like an odometer, the last outer level fastest.
        int l = L - 2;
        while (l >= 0 && ++index[l] == sizes[l]) {
            index[l] = 0;
            --l;
        }
        if (l < 0)
            break;
        for (int m = l + 1; m < L; ++m)
            for (int t = 0; t < T; ++t)
                addPacked(prefix[m * T + t], prefix[(m - 1) * T + t],
                          tables.levels[m - 1][static_cast<std::size_t>(index[m - 1]) * T + t]);
    }
    // Costs were finite, only the separation failed: that is no reason for MII's prior form.
    result.finite = found || (scored && !ends.empty());
    for (int l = 0; l < L; ++l)
        result.headingsRad[grid.receivers[l]] = grid.candidates[l][found ? bestIndex[l] : 0];
    if (!found && !ends.empty()) // no separated combination: as far apart as the rest allows
        result.headingsRad = context.farthestHeadings(grid.receivers, std::move(result.headingsRad));
    return result;
}

} // namespace

double traceTimesInverse(const SymmetricPacked4 &c, const SymmetricPacked4 &b)
{
    return traceTimesInverseInline(c, b);
}

std::vector<double> turnBoxHeadings(const PolicyContext &context, int receiver, int gridPoints)
{
    const ReceiverKinematics &r = context.receivers[receiver];
    if (!r.mobile || !(r.maxTurnRad > 0.0) || gridPoints <= 1)
        return {r.headingRad};
    const bool fullCircle = r.maxTurnRad >= kPi - 1e-12;
    const double c = fullCircle ? kPi : r.maxTurnRad;
    const int count = fullCircle ? gridPoints - 1 : gridPoints; // -180 and +180 are one heading
    const double span = gridPoints - 1;
    std::vector<double> headings(count);
    for (int k = 0; k < count; ++k)
        headings[k] = r.headingRad + c * ((2.0 * k - span) / span); // exactly -C, 0 (odd G), +C
    return headings;
}

std::size_t HeadingGrid::combinations() const
{
    std::size_t n = 1;
    for (const std::vector<double> &c : candidates)
        n *= c.size();
    return n;
}

HeadingGrid makeHeadingGrid(const PolicyContext &context, int gridPoints)
{
    HeadingGrid grid;
    grid.receivers = context.mobileReceivers();
    for (int i : grid.receivers) {
        std::vector<double> candidates = turnBoxHeadings(context, i, gridPoints);
        if (context.constrained()) {
            const NearbyZones near = context.zonesNear(i);
            std::vector<double> kept;
            for (double h : candidates)
                if (context.keepsStandoff(i, h) && context.stepClearOfZones(i, h, near))
                    kept.push_back(h);
            if (kept.empty())
                kept.push_back(context.farthestHeading(i)); // MODEL.md 7.6, 11.2: the fallback
            candidates.swap(kept);
        }
        grid.candidates.push_back(std::move(candidates));
    }
    return grid;
}

GridSearchResult ecmGridSearch(const PolicyContext &context, const HeadingGrid &grid)
{
    // J_t = tr(W A B_t^-1 A^T) + tr(W Q) = tr(A^T W A B_t^-1) + const, B_t = P_t^-1 + Phi_t
    // (eq. 17); the constant does not move the minimiser, so the score is -sum_t w_t tr(C B_t^-1).
    const GridTables tables = makeTables(context, grid, std::vector<char>(context.targets.size(), 1));
    const Mat4 c = context.A.transpose() * context.ecmWeights.asDiagonal() * context.A;
    const int T = tables.targets;
    std::vector<SymmetricPacked4> scaledC(T); // D_t C D_t
    std::vector<double> weights;
    for (int t = 0; t < T; ++t) {
        scaledC[t] = scaledPacked(c, tables.scale[t]);
        weights.push_back(context.targets[t].weight);
    }
    return enumerateGrid(context, grid, tables, -std::numeric_limits<double>::infinity(),
                         [&](const SymmetricPacked4 *prefix, const SymmetricPacked4 *last) {
                             double cost = 0.0;
                             SymmetricPacked4 b;
                             for (int t = 0; t < T; ++t) {
                                 if (last)
                                     addPacked(b, prefix[t], last[t]);
                                 else
                                     b = prefix[t];
                                 cost += weights[t] * traceTimesInverseInline(scaledC[t], b);
                             }
                             return -cost;
                         },
                         [](const SymmetricPacked4 *, const SymmetricPacked4 *) { return true; });
}

GridSearchResult miiGridSearch(const PolicyContext &context, const HeadingGrid &grid,
                               const std::vector<char> &priorForms)
{
    const GridTables tables = makeTables(context, grid, priorForms);
    const int T = tables.targets;
    std::vector<double> weights;
    for (const PredictedTarget &t : context.targets)
        weights.push_back(t.weight);
    auto summed = [](SymmetricPacked4 &m, const SymmetricPacked4 *prefix, const SymmetricPacked4 *last, int t) {
        if (last)
            addPacked(m, prefix[t], last[t]);
        else
            m = prefix[t];
    };
    // The fast determinant does not test definiteness: a new best must also factorise (the -inf
    // of ln det for a matrix that is not positive definite, as miiTargetLogDet has it).
    auto positiveDefinite = [&](const SymmetricPacked4 *prefix, const SymmetricPacked4 *last) {
        SymmetricPacked4 m;
        for (int t = 0; t < T; ++t) {
            if (weights[t] == 0.0)
                continue;
            summed(m, prefix, last, t);
            if (!(ldltDeterminant(m) > 0.0))
                return false;
        }
        return true;
    };
    if (T == 1 && weights[0] > 0.0) {
        // One target: ln det is monotone in det, so compare determinants (a score must exceed 0).
        return enumerateGrid(
            context, grid, tables, 0.0,
            [&](const SymmetricPacked4 *prefix, const SymmetricPacked4 *last) {
                SymmetricPacked4 m;
                summed(m, prefix, last, 0);
                return cofactorDeterminant(m);
            },
            positiveDefinite);
    }
    constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
    return enumerateGrid(
        context, grid, tables, kMinusInfinity,
        [&](const SymmetricPacked4 *prefix, const SymmetricPacked4 *last) {
            double total = 0.0; // sum_t w_t ln det M_t (MODEL.md 8)
            SymmetricPacked4 m;
            for (int t = 0; t < T; ++t) {
                if (weights[t] == 0.0)
                    continue;
                summed(m, prefix, last, t);
                const double det = cofactorDeterminant(m);
                if (!(det > 0.0))
                    return kMinusInfinity;
                total += weights[t] * std::log(det);
            }
            return total;
        },
        positiveDefinite);
}

std::vector<double> headingsInsideTurnBoxes(const PolicyContext &context, std::vector<double> headingsRad)
{
    headingsRad.resize(context.receivers.size());
    for (int i = 0; i < context.receiverCount(); ++i) {
        const ReceiverKinematics &r = context.receivers[i];
        double &h = headingsRad[i];
        if (!r.mobile || !std::isfinite(h)) {
            h = r.headingRad;
            continue;
        }
        if (std::abs(h - r.headingRad) > r.maxTurnRad)
            h = r.headingRad + std::clamp(h - r.headingRad, -r.maxTurnRad, r.maxTurnRad);
    }
    return headingsRad;
}

} // namespace msts
