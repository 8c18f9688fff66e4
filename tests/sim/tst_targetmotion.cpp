// Target manoeuvres (MODEL.md 11.3) against the closed-form motion: a noise-free target turning
// 3 deg/s for 30 s has turned by 90 deg on the circle of radius v / omega; one accelerating 4
// m/s^2 for 10 s covers v t + a t^2 / 2 at speed v + a t; outside its manoeuvres it flies straight.
#include "TestSupport.h"
#include "sim/Simulation.h"
#include "sim/TargetMotion.h"

#include <QtTest>

#include <cmath>

using namespace msts;

namespace {

Scenario noiseFreeTarget(std::vector<Manoeuvre> manoeuvres, double durationS)
{
    Scenario s = test::paperScenario();
    s.time.durationS = durationS;
    s.policy.name = "fixed";
    Target &t = s.targets.front();
    t.positionM = Vec2(1000.0, 50000.0);
    t.speedMps = 100.0;
    t.headingDeg = 0.0; // east
    t.processNoise = Vec4::Zero();
    t.manoeuvres = std::move(manoeuvres);
    return s;
}

std::vector<Vec4> truths(const Scenario &s)
{
    Simulation sim(s, 0, s.policy.name);
    std::vector<Vec4> out{sim.initialRecord().tracks.front().truth};
    while (!sim.finished())
        out.push_back(sim.step().tracks.front().truth);
    return out;
}

} // namespace

class TestTargetMotion : public QObject {
    Q_OBJECT

  private slots:
    void turnFollowsTheCircle();
    void accelerationFollowsTheKinematics();
    void manoeuvreActsOnItsStepsOnly();
    void speedNeverGoesBelowZero();
};

void TestTargetMotion::turnFollowsTheCircle()
{
    const Scenario s = noiseFreeTarget({{0.0, 30.0, 3.0, 0.0}}, 40.0);
    const std::vector<Vec4> x = truths(s);
    const double omega = 3.0 * kPi / 180.0;
    const double radius = 100.0 / omega;                           // 1909.86 m
    const Vec2 centre = Vec2(1000.0, 50000.0) + Vec2(0.0, radius); // left of an eastward track
    for (int k = 0; k <= 30; ++k) {
        const double angle = omega * k; // turned so far
        const Vec2 expected = centre + radius * Vec2(std::sin(angle), -std::cos(angle));
        QVERIFY2((positionOf(x[k]) - expected).norm() < 1e-6,
                 qPrintable(QStringLiteral("step %1: off by %2 m").arg(k).arg((positionOf(x[k]) - expected).norm())));
        QVERIFY(std::abs(velocityOf(x[k]).norm() - 100.0) < 1e-9);
    }
    // 90 deg after 30 s: heading north, to rounding; then straight on at 100 m/s.
    QVERIFY(std::abs(std::atan2(x[30][3], x[30][2]) - kPi / 2.0) < 1e-12);
    QVERIFY((positionOf(x[40]) - (positionOf(x[30]) + 10.0 * velocityOf(x[30]))).norm() < 1e-6);
}

void TestTargetMotion::accelerationFollowsTheKinematics()
{
    const Scenario s = noiseFreeTarget({{5.0, 10.0, 0.0, 4.0}}, 20.0);
    const std::vector<Vec4> x = truths(s);
    // 5 s at 100 m/s, then 10 s from 100 to 140 m/s: 500 + 100 * 10 + 4 * 100 / 2 = 1700 m.
    QVERIFY(std::abs(x[15][0] - (1000.0 + 1700.0)) < 1e-6);
    QVERIFY(std::abs(x[15][2] - 140.0) < 1e-9);
    QVERIFY(std::abs(x[15][1] - 50000.0) < 1e-9);
    QVERIFY(std::abs(x[20][0] - (2700.0 + 5.0 * 140.0)) < 1e-6);
}

void TestTargetMotion::manoeuvreActsOnItsStepsOnly()
{
    Target t;
    t.manoeuvres = {{10.0, 5.0, 2.0, 0.0}, {20.0, 1.0, 0.0, -3.0}};
    QVERIFY(!manoeuvreAt(t, 10.0)); // start < t
    QCOMPARE(manoeuvreAt(t, 10.5)->turnRateDegPerS, 2.0);
    QCOMPARE(manoeuvreAt(t, 15.0)->turnRateDegPerS, 2.0); // t <= start + duration
    QVERIFY(!manoeuvreAt(t, 15.5));
    QCOMPARE(manoeuvreAt(t, 21.0)->accelMps2, -3.0);
    // Without one the step is A x, bit for bit.
    Mat4 A = Mat4::Identity();
    A(0, 2) = A(1, 3) = 1.0;
    const Vec4 x(1.0, 2.0, 3.0, 4.0);
    QCOMPARE(truthStep(t, x, 17.0, 1.0, A), Vec4(A * x));
    // A zero turn rate is a straight step.
    QVERIFY((manoeuvreStep(x, 0.0, 0.0, 1.0) - A * x).norm() < 1e-15);
}

void TestTargetMotion::speedNeverGoesBelowZero()
{
    const Vec4 next = manoeuvreStep(Vec4(0.0, 0.0, 10.0, 0.0), 0.0, -100.0, 1.0);
    QCOMPARE(velocityOf(next).norm(), 0.0);
}

QTEST_APPLESS_MAIN(TestTargetMotion)
#include "tst_targetmotion.moc"
