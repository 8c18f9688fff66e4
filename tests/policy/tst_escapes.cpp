// The recursive feasibility of the moving constraints (MODEL.md 7.6, 11.2; docs/model.md 7.6,
// 7.8), judged from the outcome. The standoff: a receiver that always flies the feasible heading
// closest to a constant-velocity target (the worst a greedy policy can do) is flown step by step,
// and this file checks with its own sampling of every leg that it never comes within d_min and
// always has a feasible heading. The separation: two receivers that always fly the separated pair
// of headings that brings them closest. Judged by the step's end alone (the old rule) both are
// trapped, so the tests can fail. The spread unit against the carried-forward covariance.
#include "TestSupport.h"
#include "filter/Ekf.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

using namespace msts;

namespace {

constexpr double kStandoffM = 2000.0;
constexpr int kLegSamples = 40;
constexpr int kSteps = 400;

struct Layout {
    ReceiverKinematics receiver;
    std::vector<Vec4> targets; // true states, moving at constant velocity
};

// A receiver 1 to 4 km outside the standoff circle of the first target, heading anywhere; one or
// two targets slower than it (up to 0.9 V).
Layout randomLayout(std::mt19937 &rng)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Layout layout;
    ReceiverKinematics &r = layout.receiver;
    r.speedMps = 60.0 + 80.0 * unit(rng);
    r.maxTurnRad = degToRad(8.0 + 22.0 * unit(rng));
    r.headingRad = 2.0 * kPi * unit(rng);
    r.velocityMps = r.speedMps * unitVector(r.headingRad);
    const int targets = unit(rng) < 0.3 ? 2 : 1;
    for (int t = 0; t < targets; ++t) {
        const double bearing = 2.0 * kPi * unit(rng);
        const double distance = kStandoffM + 1000.0 + 3000.0 * unit(rng) + 8000.0 * t;
        const Vec2 velocity = 0.9 * r.speedMps * unit(rng) * unitVector(2.0 * kPi * unit(rng));
        layout.targets.push_back(
            Vec4(distance * std::cos(bearing), distance * std::sin(bearing), velocity.x(), velocity.y()));
    }
    return layout;
}

// What the policy sees at the next step: the targets predicted exactly, with a small covariance.
PolicyContext contextAt(const Layout &layout, const std::vector<Vec4> &predicted)
{
    PolicyContext context;
    context.stepS = 1.0;
    context.standoffM = kStandoffM;
    context.receivers = {layout.receiver};
    for (const Vec4 &x : predicted) {
        PredictedTarget t;
        t.x = x;
        t.P = Mat4::Identity();
        context.targets.push_back(t);
    }
    context.chooseStandoffMargins();
    return context;
}

// How far a leg, both moving straight, comes inside the standoff circle, from kLegSamples + 1
// points of it. The standoff holds at the step ends; between them the relative motion is a chord
// of length c: with both ends outside the circle, |p(f)|^2 = (1-f)|a|^2 + f|b|^2 - f(1-f)c^2
// >= d_min^2 - f(1-f)c^2, so it may dip that far inside and no farther.
double sampledLegIntrusion(const Vec2 &from, const Vec2 &to, const Vec4 &targetBefore, const Vec4 &targetAfter)
{
    const Vec2 relativeFrom = from - targetBefore.head<2>();
    const Vec2 relativeTo = to - targetAfter.head<2>();
    const double chord = (relativeTo - relativeFrom).norm();
    double intrusion = -std::numeric_limits<double>::infinity();
    for (int s = 0; s <= kLegSamples; ++s) {
        const double f = static_cast<double>(s) / kLegSamples;
        const double floor = std::sqrt(kStandoffM * kStandoffM - f * (1.0 - f) * chord * chord);
        intrusion = std::max(intrusion, floor - (relativeFrom + f * (relativeTo - relativeFrom)).norm());
    }
    return intrusion;
}

// The heading of the candidates whose step ends closest to a target: a greedy policy's pull.
double closestToTargets(const PolicyContext &context, const std::vector<double> &candidates)
{
    double best = candidates.front();
    double bestDistance = std::numeric_limits<double>::infinity();
    for (double h : candidates) {
        const Vec2 end = context.receiverAt(0, h).positionM;
        for (const PredictedTarget &t : context.targets) {
            const double d = (end - t.x.head<2>()).norm();
            if (d < bestDistance) {
                bestDistance = d;
                best = h;
            }
        }
    }
    return best;
}

enum class Rule { Escape, StepEndOnly };

struct Outcome {
    bool trapped = false;  // a step with no feasible heading
    double intrusionM = 0; // the most any leg flown came inside the circle beyond its chord's dip
};

Outcome fly(Layout layout, Rule rule)
{
    Outcome outcome;
    outcome.intrusionM = -std::numeric_limits<double>::infinity();
    const Mat4 A = transitionMatrix(1.0);
    for (int k = 0; k < kSteps; ++k) {
        std::vector<Vec4> next;
        for (const Vec4 &x : layout.targets)
            next.push_back(A * x);
        const PolicyContext context = contextAt(layout, next);
        std::vector<double> candidates;
        if (rule == Rule::Escape) {
            for (const HeadingInterval &a : context.feasibleIntervals(0)) {
                candidates.push_back(a.loRad);
                candidates.push_back(a.hiRad);
                candidates.push_back(0.5 * (a.loRad + a.hiRad));
            }
        } else {
            const HeadingInterval box = context.turnBox(0);
            for (int s = 0; s <= 720; ++s) {
                const double h = box.loRad + (box.hiRad - box.loRad) * s / 720;
                if (context.standoffMargin(0, h) >= 0.0)
                    candidates.push_back(h);
            }
        }
        if (candidates.empty()) {
            outcome.trapped = true;
            return outcome;
        }
        const double heading = closestToTargets(context, candidates);
        const ReceiverKinematics moved = context.receiverAt(0, heading);
        for (std::size_t t = 0; t < next.size(); ++t)
            outcome.intrusionM =
                std::max(outcome.intrusionM,
                         sampledLegIntrusion(layout.receiver.positionM, moved.positionM, layout.targets[t], next[t]));
        layout.receiver = moved;
        layout.targets = next;
    }
    return outcome;
}

// Two receivers 1.2 to 6 km apart, at random headings, speeds and turn limits.
std::vector<ReceiverKinematics> randomPair(std::mt19937 &rng)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<ReceiverKinematics> pair(2);
    const double gap = 1200.0 + 4800.0 * unit(rng);
    const double bearing = 2.0 * kPi * unit(rng);
    for (int i = 0; i < 2; ++i) {
        ReceiverKinematics &r = pair[i];
        r.positionM = i == 0 ? Vec2::Zero() : Vec2(gap * unitVector(bearing));
        r.speedMps = 60.0 + 80.0 * unit(rng);
        r.maxTurnRad = degToRad(8.0 + 22.0 * unit(rng));
        r.headingRad = 2.0 * kPi * unit(rng);
        r.velocityMps = r.speedMps * unitVector(r.headingRad);
    }
    return pair;
}

constexpr double kSeparationM = 1000.0;
constexpr int kPairGrid = 15;

// Flies the pair kSteps steps, each time the pair of grid headings (kPairGrid per receiver) that
// brings them closest among those the rule allows; the least distance seen, or -1 when a step
// had no allowed pair.
double flyPair(std::vector<ReceiverKinematics> pair, Rule rule)
{
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k < kSteps; ++k) {
        PolicyContext context;
        context.stepS = 1.0;
        context.receivers = pair;
        auto airspace = std::make_shared<Airspace>();
        airspace->minSeparationM = kSeparationM;
        context.airspace = airspace;
        double bestDistance = std::numeric_limits<double>::infinity();
        std::vector<double> best;
        const HeadingInterval a = context.turnBox(0), b = context.turnBox(1);
        for (int s = 0; s < kPairGrid; ++s)
            for (int t = 0; t < kPairGrid; ++t) {
                const std::vector<double> headings{a.loRad + (a.hiRad - a.loRad) * s / (kPairGrid - 1),
                                                   b.loRad + (b.hiRad - b.loRad) * t / (kPairGrid - 1)};
                const double d =
                    (context.receiverAt(0, headings[0]).positionM - context.receiverAt(1, headings[1]).positionM)
                        .norm();
                const bool allowed = rule == Rule::Escape ? context.separated(headings) : d >= kSeparationM;
                if (allowed && d < bestDistance) {
                    bestDistance = d;
                    best = headings;
                }
            }
        if (best.empty())
            return -1.0;
        pair = {context.receiverAt(0, best[0]), context.receiverAt(1, best[1])};
        least = std::min(least, (pair[0].positionM - pair[1].positionM).norm());
    }
    return least;
}

} // namespace

class TestEscapes : public QObject {
    Q_OBJECT

  private slots:
    // positionSpreadM(t) is the root of the trace of the position block of A(t) P A(t)^T, for
    // random covariances and times.
    void spreadIsTheRmsPositionError()
    {
        std::mt19937 rng(7);
        std::normal_distribution<double> normal;
        for (int trial = 0; trial < 200; ++trial) {
            Mat4 L;
            for (int i = 0; i < 16; ++i)
                L.data()[i] = normal(rng) * (i % 4 < 2 ? 30.0 : 2.0);
            PredictedTarget t;
            t.P = L * L.transpose() + 1e-3 * Mat4::Identity();
            const double afterS = std::uniform_real_distribution<double>(0.0, 60.0)(rng);
            const Mat4 A = transitionMatrix(afterS);
            const Eigen::Matrix2d block = (A * t.P * A.transpose()).topLeftCorner<2, 2>();
            const double expected = std::sqrt(block.trace());
            QVERIFY2(
                std::abs(t.positionSpreadM(afterS) - expected) <= 1e-9 * expected,
                qPrintable(
                    QStringLiteral("trial %1: %2 against %3").arg(trial).arg(t.positionSpreadM(afterS)).arg(expected)));
        }
    }

    // The greedy receiver with the escape rule is never trapped and never inside d_min; with the
    // step-end rule alone some are trapped (which shows the layouts test something).
    void greedyReceiverIsNeverTrapped()
    {
        std::mt19937 rng(2010);
        int trappedWithoutEscape = 0;
        constexpr int kLayouts = 120;
        for (int layoutIndex = 0; layoutIndex < kLayouts; ++layoutIndex) {
            const Layout layout = randomLayout(rng);
            const Outcome escape = fly(layout, Rule::Escape);
            QVERIFY2(!escape.trapped, qPrintable(QStringLiteral("layout %1 left without a heading").arg(layoutIndex)));
            QVERIFY2(escape.intrusionM <= 1e-5,
                     qPrintable(QStringLiteral("layout %1 came %2 m inside").arg(layoutIndex).arg(escape.intrusionM)));
            if (fly(layout, Rule::StepEndOnly).trapped)
                ++trappedWithoutEscape;
        }
        qInfo("%d of %d layouts trap the step-end rule", trappedWithoutEscape, kLayouts);
        QVERIFY(trappedWithoutEscape > 0);
    }

    // Two receivers pulled together keep the separation for ever with canSeparate; with the step
    // ends' distance alone some pairs are trapped.
    void pairPulledTogetherStaysSeparated()
    {
        std::mt19937 rng(11);
        int trappedWithoutEscape = 0;
        constexpr int kPairs = 60;
        for (int p = 0; p < kPairs; ++p) {
            const std::vector<ReceiverKinematics> pair = randomPair(rng);
            const double least = flyPair(pair, Rule::Escape);
            QVERIFY2(least >= kSeparationM - 1e-6,
                     qPrintable(QStringLiteral("pair %1: %2")
                                    .arg(p)
                                    .arg(least < 0 ? QStringLiteral("trapped") : QString::number(least))));
            if (flyPair(pair, Rule::StepEndOnly) < 0.0)
                ++trappedWithoutEscape;
        }
        qInfo("%d of %d pairs trap the step-end rule", trappedWithoutEscape, kPairs);
        QVERIFY(trappedWithoutEscape > 0);
    }
};

QTEST_GUILESS_MAIN(TestEscapes)
#include "tst_escapes.moc"
