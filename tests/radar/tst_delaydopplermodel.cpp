// Tests of DelayDopplerModel (MODEL.md sec. 4; paper eq. 1-2 and 34): h(x) against a direct
// implementation of the paper's equations written here, H against central finite differences of
// h, the heading sensitivity of H, R and H^T R^-1 H against finite differences along a receiver
// move, and the exclusion of channels closer than 1 m to either end.
#include "radar/DelayDopplerModel.h"
#include "MatrixCompare.h"
#include "TestSupport.h"

#include <QtTest/QtTest>

#include <array>
#include <cmath>
#include <limits>
#include <random>

using namespace msts;

namespace {

// The test's own constants (MODEL.md sec. 1), not the project's.
constexpr double kC = 299792458.0;
constexpr double kTestPi = 3.14159265358979323846;

// A geometry as plain numbers (a QTest data column).
struct GeometrySpec {
    std::array<double, 4> target{}; // x, y, Vx, Vy
    std::array<double, 2> txPos{};
    std::array<double, 2> txVel{};
    std::array<double, 2> rxPos{};
    std::array<double, 2> rxVel{};
};

Vec4 targetOf(const GeometrySpec &g) { return {g.target[0], g.target[1], g.target[2], g.target[3]}; }

ChannelGeometry channelGeometryOf(const GeometrySpec &g)
{
    ChannelGeometry c;
    c.transmitterPositionM = {g.txPos[0], g.txPos[1]};
    c.transmitterVelocityMps = {g.txVel[0], g.txVel[1]};
    c.receiverPositionM = {g.rxPos[0], g.rxPos[1]};
    c.receiverVelocityMps = {g.rxVel[0], g.rxVel[1]};
    return c;
}

// Paper eq. (1)-(2) with the transmitter generalised as in MODEL.md sec. 4, in seconds and hertz,
// written component by component from the equations.
struct DirectMeasurement {
    double delayS = 0.0;
    double dopplerHz = 0.0;
};

DirectMeasurement directDelayDoppler(const GeometrySpec &g, double wavelengthM, MeasurementKind kind)
{
    const double px = g.target[0], py = g.target[1], vx = g.target[2], vy = g.target[3];
    const double dt = std::hypot(px - g.txPos[0], py - g.txPos[1]);
    const double dr = std::hypot(px - g.rxPos[0], py - g.rxPos[1]);
    DirectMeasurement m;
    m.delayS = (dt + dr) / kC;
    if (kind == MeasurementKind::Tdoa)
        m.delayS -= std::hypot(g.rxPos[0] - g.txPos[0], g.rxPos[1] - g.txPos[1]) / kC;
    const double transmitterTerm = ((vx - g.txVel[0]) * (px - g.txPos[0]) + (vy - g.txVel[1]) * (py - g.txPos[1])) / dt;
    const double receiverTerm = ((vx - g.rxVel[0]) * (px - g.rxPos[0]) + (vy - g.rxVel[1]) * (py - g.rxPos[1])) / dr;
    m.dopplerHz = (transmitterTerm + receiverTerm) / wavelengthM;
    return m;
}

// d_t + d_r with every body moved for t seconds at its velocity.
double bistaticRangeAt(const GeometrySpec &g, double t)
{
    const double px = g.target[0] + t * g.target[2], py = g.target[1] + t * g.target[3];
    const double tx = g.txPos[0] + t * g.txVel[0], ty = g.txPos[1] + t * g.txVel[1];
    const double rx = g.rxPos[0] + t * g.rxVel[0], ry = g.rxPos[1] + t * g.rxVel[1];
    return std::hypot(px - tx, py - ty) + std::hypot(px - rx, py - ry);
}

// A seeded generator with a platform-independent uniform transform.
class TestRng {
public:
    explicit TestRng(std::uint64_t seed) : m_engine(seed) {}
    double uniform(double lo, double hi) { return lo + (hi - lo) * double(m_engine() >> 11) * 0x1.0p-53; }
    std::array<double, 2> point(double halfWidthM) { return {uniform(-halfWidthM, halfWidthM), uniform(-halfWidthM, halfWidthM)}; }
    std::array<double, 2> velocity(double maxSpeedMps)
    {
        const double speed = uniform(0.0, maxSpeedMps);
        const double heading = uniform(-kTestPi, kTestPi);
        return {speed * std::cos(heading), speed * std::sin(heading)};
    }

private:
    std::mt19937_64 m_engine;
};

// Positions within 100 km of the origin, speeds up to 300 m/s, both ends at least minRangeM away.
GeometrySpec randomGeometry(TestRng &rng, bool movingTransmitter, double minRangeM = 500.0)
{
    for (;;) {
        GeometrySpec g;
        const auto p = rng.point(100e3);
        const auto v = rng.velocity(300.0);
        g.target = {p[0], p[1], v[0], v[1]};
        g.txPos = rng.point(100e3);
        g.txVel = movingTransmitter ? rng.velocity(300.0) : std::array<double, 2>{0.0, 0.0};
        g.rxPos = rng.point(100e3);
        g.rxVel = rng.velocity(300.0);
        const double dt = std::hypot(p[0] - g.txPos[0], p[1] - g.txPos[1]);
        const double dr = std::hypot(p[0] - g.rxPos[0], p[1] - g.rxPos[1]);
        if (dt >= minRangeM && dr >= minRangeM)
            return g;
    }
}

Scenario scenarioWithFloor(double floorDelayS, double floorDopplerHz)
{
    Scenario s;
    s.measurement.floorDelayS = floorDelayS;
    s.measurement.floorDopplerHz = floorDopplerHz;
    return s;
}

// The paper's transmitter, receiver and target (MODEL.md sec. 10), with an optional accuracy floor.
ChannelRadar paperRadar(double floorDelayS = 0.0, double floorDopplerHz = 0.0)
{
    return makeChannelRadar(Transmitter{}, Receiver{}, Target{}, scenarioWithFloor(floorDelayS, floorDopplerHz));
}

GeometrySpec paperGeometry()
{
    GeometrySpec g;
    const double heading = 85.0 * kTestPi / 180.0;
    g.target = {0.0, 50e3, 100.0 * std::cos(heading), 100.0 * std::sin(heading)};
    g.rxPos = {10e3, 20e3};
    g.rxVel = {80.0 * std::sqrt(2.0), 0.0};
    return g;
}

GeometrySpec movingTransmitterGeometry()
{
    GeometrySpec g;
    g.target = {5e3, 40e3, -200.0, 30.0};
    g.txPos = {-20e3, 5e3};
    g.txVel = {150.0, -80.0};
    g.rxPos = {30e3, -10e3};
    g.rxVel = {-50.0, 100.0};
    return g;
}

} // namespace

Q_DECLARE_METATYPE(GeometrySpec)
Q_DECLARE_METATYPE(msts::MeasurementKind)

class TestDelayDopplerModel : public QObject {
    Q_OBJECT

private slots:
    void measurementMatchesPaperEquations_data();
    void measurementMatchesPaperEquations();
    void measurementMatchesPaperEquationsRandom_data();
    void measurementMatchesPaperEquationsRandom();
    void jacobianMatchesFiniteDifferences_data();
    void jacobianMatchesFiniteDifferences();
    void sensitivityMatchesFiniteDifferences_data();
    void sensitivityMatchesFiniteDifferences();
    void channelInformationIsHtRinvH();
    void addedInformationIsHtRinvH();
    void channelsCloserThanOneMetreAreExcluded_data();
    void channelsCloserThanOneMetreAreExcluded();

private:
    static QString mismatchWithDirectModel(const GeometrySpec &spec, MeasurementKind kind);
};

// Empty when evaluateChannel agrees with the direct model at this geometry, else what differs.
QString TestDelayDopplerModel::mismatchWithDirectModel(const GeometrySpec &spec, MeasurementKind kind)
{
    const ChannelRadar radar = paperRadar();
    const ChannelEvaluation ch = evaluateChannel(radar, targetOf(spec), channelGeometryOf(spec), kind);
    if (!ch.usable)
        return QStringLiteral("channel not usable");

    const double lambda = kC / 10e9;
    if (!(std::abs(radar.wavelengthM - lambda) <= 1e-15 * lambda))
        return QStringLiteral("wavelength %1, expected %2").arg(radar.wavelengthM, 0, 'g', 17).arg(lambda, 0, 'g', 17);
    const DirectMeasurement direct = directDelayDoppler(spec, lambda, kind);

    auto differs = [](double actual, double expected, double relTol, double absTol) {
        return !(std::abs(actual - expected) <= relTol * std::abs(expected) + absTol);
    };
    auto describe = [](const char *what, double actual, double expected) {
        return QStringLiteral("%1: %2, expected %3").arg(QLatin1String(what)).arg(actual, 0, 'g', 17).arg(expected, 0, 'g', 17);
    };

    // Scaled units: z = [c tau, lambda f].
    const double rangeSum = kC * direct.delayS;
    const double rangeRate = lambda * direct.dopplerHz;
    if (differs(ch.z(0), rangeSum, 1e-12, 1e-9))
        return describe("range sum c tau (m)", ch.z(0), rangeSum);
    if (differs(ch.z(1), rangeRate, 1e-12, 1e-9))
        return describe("range rate lambda f (m/s)", ch.z(1), rangeRate);
    // And back to seconds and hertz through the project's conversions.
    if (differs(delaySFromRangeSumM(ch.z(0)), direct.delayS, 1e-12, 1e-17))
        return describe("delay (s)", delaySFromRangeSumM(ch.z(0)), direct.delayS);
    if (differs(dopplerHzFromRangeRateMps(ch.z(1), radar.wavelengthM), direct.dopplerHz, 1e-12, 1e-7))
        return describe("Doppler (Hz)", dopplerHzFromRangeRateMps(ch.z(1), radar.wavelengthM), direct.dopplerHz);

    const double dt = std::hypot(spec.target[0] - spec.txPos[0], spec.target[1] - spec.txPos[1]);
    const double dr = std::hypot(spec.target[0] - spec.rxPos[0], spec.target[1] - spec.rxPos[1]);
    if (differs(ch.dtM, dt, 1e-12, 0.0))
        return describe("d_t (m)", ch.dtM, dt);
    if (differs(ch.drM, dr, 1e-12, 0.0))
        return describe("d_r (m)", ch.drM, dr);

    // The paper's sign convention: the Doppler term is the rate of growth of the bistatic range
    // d_t + d_r (the tdoa direct path does not change the Doppler). Central difference in time
    // with a step small against the time the bodies take to cross the shorter range.
    const double relativeSpeed = std::hypot(spec.target[2] - spec.txVel[0], spec.target[3] - spec.txVel[1])
        + std::hypot(spec.target[2] - spec.rxVel[0], spec.target[3] - spec.rxVel[1]);
    const double h = 1e-4 * std::min(dt, dr) / (relativeSpeed + 1.0);
    const double rangeGrowth = (bistaticRangeAt(spec, h) - bistaticRangeAt(spec, -h)) / (2.0 * h);
    if (differs(ch.z(1), rangeGrowth, 0.0, 1e-6 * (std::abs(rangeGrowth) + relativeSpeed + 1.0)))
        return describe("range rate against d(d_t + d_r)/dt", ch.z(1), rangeGrowth);
    return {};
}

void TestDelayDopplerModel::measurementMatchesPaperEquations_data()
{
    QTest::addColumn<GeometrySpec>("spec");
    QTest::addColumn<MeasurementKind>("kind");

    QTest::newRow("paper geometry, delay") << paperGeometry() << MeasurementKind::Delay;
    QTest::newRow("paper geometry, tdoa") << paperGeometry() << MeasurementKind::Tdoa;
    QTest::newRow("moving transmitter, delay") << movingTransmitterGeometry() << MeasurementKind::Delay;
    QTest::newRow("moving transmitter, tdoa") << movingTransmitterGeometry() << MeasurementKind::Tdoa;

    GeometrySpec between; // target on the baseline: e_t = -e_r, the range sum is stationary
    between.target = {10e3, 0.0, 50.0, 50.0};
    between.rxPos = {20e3, 0.0};
    QTest::newRow("target on the baseline, delay") << between << MeasurementKind::Delay;
    QTest::newRow("target on the baseline, tdoa") << between << MeasurementKind::Tdoa;

    GeometrySpec still; // nothing moves: zero Doppler
    still.target = {-3e3, 7e3, 0.0, 0.0};
    still.txPos = {1e3, 1e3};
    still.rxPos = {-8e3, -2e3};
    QTest::newRow("nothing moves") << still << MeasurementKind::Delay;

    GeometrySpec monostatic; // receiver at the transmitter: tdoa delay is 2 d / c - 0
    monostatic.target = {30e3, 40e3, -60.0, -80.0};
    monostatic.rxPos = {0.0, 0.0};
    QTest::newRow("co-located receiver, tdoa") << monostatic << MeasurementKind::Tdoa;

    GeometrySpec sameVelocity; // transmitter and receiver moving with the target: zero Doppler
    sameVelocity.target = {12e3, -4e3, 120.0, -35.0};
    sameVelocity.txPos = {-5e3, 9e3};
    sameVelocity.txVel = {120.0, -35.0};
    sameVelocity.rxPos = {25e3, 2e3};
    sameVelocity.rxVel = {120.0, -35.0};
    QTest::newRow("everything moving together") << sameVelocity << MeasurementKind::Delay;
}

void TestDelayDopplerModel::measurementMatchesPaperEquations()
{
    QFETCH(GeometrySpec, spec);
    QFETCH(MeasurementKind, kind);
    const QString mismatch = mismatchWithDirectModel(spec, kind);
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
}

void TestDelayDopplerModel::measurementMatchesPaperEquationsRandom_data()
{
    QTest::addColumn<MeasurementKind>("kind");
    QTest::addColumn<bool>("movingTransmitter");
    QTest::addColumn<int>("seed");

    QTest::newRow("delay, ground transmitter") << MeasurementKind::Delay << false << 11;
    QTest::newRow("delay, moving transmitter") << MeasurementKind::Delay << true << 12;
    QTest::newRow("tdoa, ground transmitter") << MeasurementKind::Tdoa << false << 13;
    QTest::newRow("tdoa, moving transmitter") << MeasurementKind::Tdoa << true << 14;
}

void TestDelayDopplerModel::measurementMatchesPaperEquationsRandom()
{
    QFETCH(MeasurementKind, kind);
    QFETCH(bool, movingTransmitter);
    QFETCH(int, seed);
    TestRng rng{static_cast<std::uint64_t>(seed)};
    for (int trial = 0; trial < 300; ++trial) {
        const QString mismatch = mismatchWithDirectModel(randomGeometry(rng, movingTransmitter, 2.0), kind);
        QVERIFY2(mismatch.isEmpty(), qPrintable(QStringLiteral("random geometry %1: %2").arg(trial).arg(mismatch)));
    }
}

void TestDelayDopplerModel::jacobianMatchesFiniteDifferences_data()
{
    QTest::addColumn<MeasurementKind>("kind");
    QTest::addColumn<bool>("movingTransmitter");
    QTest::addColumn<int>("seed");

    QTest::newRow("delay, ground transmitter") << MeasurementKind::Delay << false << 21;
    QTest::newRow("delay, moving transmitter") << MeasurementKind::Delay << true << 22;
    QTest::newRow("tdoa, ground transmitter") << MeasurementKind::Tdoa << false << 23;
    QTest::newRow("tdoa, moving transmitter") << MeasurementKind::Tdoa << true << 24;
}

void TestDelayDopplerModel::jacobianMatchesFiniteDifferences()
{
    QFETCH(MeasurementKind, kind);
    QFETCH(bool, movingTransmitter);
    QFETCH(int, seed);
    const ChannelRadar radar = paperRadar();
    TestRng rng{static_cast<std::uint64_t>(seed)};
    constexpr double kRelTol = 1e-6;

    for (int trial = 0; trial < 400; ++trial) {
        const GeometrySpec spec = randomGeometry(rng, movingTransmitter);
        const Vec4 x = targetOf(spec);
        const ChannelGeometry geometry = channelGeometryOf(spec);
        const ChannelEvaluation ch = evaluateChannel(radar, x, geometry, kind);
        QVERIFY(ch.usable);

        // Central differences of h: position steps small against the ranges, velocity steps of
        // 1 m/s (h is linear in the velocity).
        Mat24 numeric;
        for (int j = 0; j < 4; ++j) {
            const double step = j < 2 ? 1e-4 * std::min(ch.dtM, ch.drM) : 1.0;
            Vec4 plus = x, minus = x;
            plus(j) += step;
            minus(j) -= step;
            const Vec2 zPlus = evaluateChannel(radar, plus, geometry, kind).z;
            const Vec2 zMinus = evaluateChannel(radar, minus, geometry, kind).z;
            numeric.col(j) = (zPlus - zMinus) / (2.0 * step);
        }

        // Tolerance relative to each entry's natural scale: unit vectors for the range sum and
        // for d(rate)/dv, |v_rel| / d for d(rate)/dp.
        const Vec2 vt = velocityOf(x) - geometry.transmitterVelocityMps;
        const Vec2 vr = velocityOf(x) - geometry.receiverVelocityMps;
        const double rateScale = vt.norm() / ch.dtM + vr.norm() / ch.drM + 1e-9;
        Mat24 tolerance = Mat24::Constant(kRelTol);
        tolerance.block<1, 2>(1, 0).setConstant(kRelTol * rateScale);

        const QString mismatch = test::matrixMismatchWithin(ch.H, numeric, tolerance);
        QVERIFY2(mismatch.isEmpty(),
                 qPrintable(QStringLiteral("random geometry %1 (d_t %2 m, d_r %3 m): %4")
                                .arg(trial)
                                .arg(ch.dtM)
                                .arg(ch.drM)
                                .arg(mismatch)));
        // d(range sum)/dv is exactly zero.
        QCOMPARE(ch.H(0, 2), 0.0);
        QCOMPARE(ch.H(0, 3), 0.0);
    }
}

void TestDelayDopplerModel::sensitivityMatchesFiniteDifferences_data()
{
    QTest::addColumn<double>("floorDelayS");
    QTest::addColumn<double>("floorDopplerHz");
    QTest::addColumn<bool>("movingTransmitter");
    QTest::addColumn<int>("seed");

    QTest::newRow("floor off") << 0.0 << 0.0 << false << 31;
    QTest::newRow("floor off, moving transmitter") << 0.0 << 0.0 << true << 32;
    QTest::newRow("floor on") << 50e-9 << 0.2 << false << 33;
    QTest::newRow("floor on, moving transmitter") << 50e-9 << 0.2 << true << 34;
    QTest::newRow("floor dominant") << 1e-6 << 5.0 << false << 35;
}

void TestDelayDopplerModel::sensitivityMatchesFiniteDifferences()
{
    QFETCH(double, floorDelayS);
    QFETCH(double, floorDopplerHz);
    QFETCH(bool, movingTransmitter);
    QFETCH(int, seed);
    const ChannelRadar radar = paperRadar(floorDelayS, floorDopplerHz);
    TestRng rng{static_cast<std::uint64_t>(seed)};
    constexpr double kRelTol = 1e-6;

    for (int trial = 0; trial < 300; ++trial) {
        const GeometrySpec spec = randomGeometry(rng, movingTransmitter);
        const Vec4 x = targetOf(spec);
        ChannelGeometry geometry = channelGeometryOf(spec);

        // A receiver flying at heading th with speed V; its step-k position and velocity move with
        // the heading as (dr, dv) = (V dt [-sin th, cos th], V [-sin th, cos th]).
        const double speed = rng.uniform(50.0, 300.0);
        const double heading = rng.uniform(-kTestPi, kTestPi);
        const double stepS = rng.uniform(0.5, 2.0);
        const Vec2 normal(-std::sin(heading), std::cos(heading));
        const Vec2 dPosition = speed * stepS * normal;
        const Vec2 dVelocity = speed * normal;
        geometry.receiverVelocityMps = speed * Vec2(std::cos(heading), std::sin(heading));

        const ChannelEvaluation ch = evaluateChannel(radar, x, geometry);
        QVERIFY(ch.usable);
        const ChannelSensitivity s = channelSensitivity(radar, x, geometry, ch, dPosition, dVelocity);
        const Mat4 dInfo = channelInformationDerivative(ch, s);

        auto movedBy = [&](double amount) {
            ChannelGeometry moved = geometry;
            moved.receiverPositionM += amount * dPosition;
            moved.receiverVelocityMps += amount * dVelocity;
            return evaluateChannel(radar, x, moved);
        };
        // Central differences with Richardson extrapolation, (4 D(h/2) - D(h)) / 3, accurate to
        // O(h^4): the step moves the receiver by 1e-5 d_r and its velocity by 1e-5 d_r / dt, and
        // the information is curved enough in the velocity that a plain central difference
        // leaves a truncation error close to the tolerance.
        const double h = 1e-5 * ch.drM / dPosition.norm();
        struct Differences {
            Mat24 dH;
            Vec2 dR;
            Mat4 dInfo;
        };
        auto centralDifferences = [&](double step) {
            const ChannelEvaluation plus = movedBy(step);
            const ChannelEvaluation minus = movedBy(-step);
            return Differences{(plus.H - minus.H) / (2.0 * step), (plus.rDiag - minus.rDiag) / (2.0 * step),
                               (channelInformation(plus) - channelInformation(minus)) / (2.0 * step)};
        };
        const Differences coarse = centralDifferences(h);
        const Differences fine = centralDifferences(0.5 * h);
        const Mat24 numericDH = (4.0 * fine.dH - coarse.dH) / 3.0;
        const Vec2 numericDR = (4.0 * fine.dR - coarse.dR) / 3.0;
        const Mat4 numericDInfo = (4.0 * fine.dInfo - coarse.dInfo) / 3.0;

        // Natural scales of the derivatives, for tolerances relative to them: the direction e_r
        // turns at |dr| / d_r, the receiver's relative velocity changes by |dv|.
        const double turn = dPosition.norm() / ch.drM;
        const Vec2 vr = velocityOf(x) - geometry.receiverVelocityMps;
        Mat24 scaleDH = Mat24::Constant(turn);
        scaleDH.block<1, 2>(1, 0).setConstant(3.0 * vr.norm() / ch.drM * turn + dVelocity.norm() / ch.drM);
        // |d diag R / d d_r| from R itself (not from the derivative under test), times |dr|.
        const double dd = 1e-3 * ch.drM;
        const Vec2 rSlope = (measurementVariance(radar, ch.dtM, ch.drM + dd) - measurementVariance(radar, ch.dtM, ch.drM - dd))
            / (2.0 * dd);
        const Vec2 scaleDR = rSlope.cwiseAbs() * dPosition.norm();
        // Error propagation through H^T R^-1 H with the scales above and H's natural scales (not
        // |H| itself: an entry of H near zero would make the tolerance smaller than the finite
        // difference's truncation error).
        const Vec2 vt = velocityOf(x) - geometry.transmitterVelocityMps;
        Mat24 scaleH = Mat24::Ones();
        scaleH.block<1, 2>(1, 0).setConstant(vt.norm() / ch.dtM + vr.norm() / ch.drM);
        Mat4 scaleDInfo = Mat4::Zero();
        for (int k = 0; k < 2; ++k)
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j)
                    scaleDInfo(i, j) += (scaleDH(k, i) * scaleH(k, j) + scaleH(k, i) * scaleDH(k, j)) / ch.rDiag(k)
                        + scaleH(k, i) * scaleH(k, j) * scaleDR(k) / (ch.rDiag(k) * ch.rDiag(k));

        const QString where = QStringLiteral("random geometry %1 (d_t %2 m, d_r %3 m, heading %4 rad): ")
                                  .arg(trial)
                                  .arg(ch.dtM)
                                  .arg(ch.drM)
                                  .arg(heading);
        // Plus the differences' rounding error, about eps |f| / h (times a few for Richardson):
        // it matters where a constant floor dominates R and the derivative is of the rest.
        const double rounding = 10.0 * std::numeric_limits<double>::epsilon() / h;
        const Mat4 info = channelInformation(ch);
        const Mat24 toleranceDH = kRelTol * scaleDH + rounding * ch.H.cwiseAbs();
        const Vec2 toleranceDR = kRelTol * scaleDR + rounding * ch.rDiag.cwiseAbs();
        const Mat4 toleranceDInfo = kRelTol * scaleDInfo + rounding * info.cwiseAbs();
        QString mismatch = test::matrixMismatchWithin(s.dH, numericDH, toleranceDH);
        QVERIFY2(mismatch.isEmpty(), qPrintable(where + QStringLiteral("dH ") + mismatch));
        mismatch = test::matrixMismatchWithin(s.dRDiag, numericDR, toleranceDR);
        QVERIFY2(mismatch.isEmpty(), qPrintable(where + QStringLiteral("dRDiag ") + mismatch));
        mismatch = test::matrixMismatchWithin(dInfo, numericDInfo, toleranceDInfo);
        QVERIFY2(mismatch.isEmpty(), qPrintable(where + QStringLiteral("d(H^T R^-1 H) ") + mismatch));
    }
}

void TestDelayDopplerModel::channelInformationIsHtRinvH()
{
    const ChannelRadar radar = paperRadar(20e-9, 0.1);
    TestRng rng(41);
    for (int trial = 0; trial < 100; ++trial) {
        const GeometrySpec spec = randomGeometry(rng, true);
        const ChannelEvaluation ch = evaluateChannel(radar, targetOf(spec), channelGeometryOf(spec));
        QVERIFY(ch.usable);
        // Sum over the two measurement rows of h_k h_k^T / R_k.
        Mat4 expected = Mat4::Zero();
        for (int k = 0; k < 2; ++k)
            expected += ch.H.row(k).transpose() * ch.H.row(k) / ch.rDiag(k);
        const Mat4 info = channelInformation(ch);
        MSTS_COMPARE_MATRIX(info, expected, 1e-12, 1e-12 * test::maxAbs(expected));
        MSTS_COMPARE_MATRIX(info, info.transpose(), 1e-14, 1e-14 * test::maxAbs(expected));
        // R from the radar equation at this channel's ranges.
        MSTS_COMPARE_MATRIX(ch.rDiag, measurementVariance(radar, ch.dtM, ch.drM), 1e-14, 0.0);
    }
}

void TestDelayDopplerModel::addedInformationIsHtRinvH()
{
    // The policies' lean path, with and without accuracy floors, against the sum of the rows'
    // h_k h_k^T / R_k formed from evaluateChannel, added onto an arbitrary symmetric matrix.
    for (const ChannelRadar &radar : {paperRadar(), paperRadar(20e-9, 0.1)}) {
        TestRng rng(43);
        for (int trial = 0; trial < 100; ++trial) {
            const GeometrySpec spec = randomGeometry(rng, true);
            const ChannelEvaluation ch = evaluateChannel(radar, targetOf(spec), channelGeometryOf(spec));
            QVERIFY(ch.usable);
            Mat4 base = Mat4::Zero();
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c <= r; ++c)
                    base(r, c) = base(c, r) = 1e-6 * (r + 1) * (c + 2);
            Mat4 expected = base;
            for (int k = 0; k < 2; ++k)
                expected += ch.H.row(k).transpose() * ch.H.row(k) / ch.rDiag(k);
            Mat4 phi = base;
            QVERIFY(addChannelInformation(radar, targetOf(spec), channelGeometryOf(spec), phi));
            MSTS_COMPARE_MATRIX(phi, expected, 1e-12, 1e-12 * test::maxAbs(expected));
            QCOMPARE(phi, phi.transpose().eval()); // exactly symmetric
        }
    }
}

void TestDelayDopplerModel::channelsCloserThanOneMetreAreExcluded_data()
{
    QTest::addColumn<GeometrySpec>("spec");
    QTest::addColumn<bool>("usable");

    // Transmitter at (1000, 2000), receiver at (-3000, 500): the target is placed near one of them.
    GeometrySpec base;
    base.txPos = {1000.0, 2000.0};
    base.txVel = {30.0, -10.0};
    base.rxPos = {-3000.0, 500.0};
    base.rxVel = {100.0, 20.0};
    auto nearTransmitter = [&](double dx, double dy) {
        GeometrySpec g = base;
        g.target = {base.txPos[0] + dx, base.txPos[1] + dy, 50.0, 60.0};
        return g;
    };
    auto nearReceiver = [&](double dx, double dy) {
        GeometrySpec g = base;
        g.target = {base.rxPos[0] + dx, base.rxPos[1] + dy, -40.0, 70.0};
        return g;
    };

    QTest::newRow("d_t 0") << nearTransmitter(0.0, 0.0) << false;
    QTest::newRow("d_t 0.5 m") << nearTransmitter(0.3, 0.4) << false;
    QTest::newRow("d_t 0.999 m") << nearTransmitter(0.0, -0.999) << false;
    QTest::newRow("d_t 1.001 m") << nearTransmitter(1.001, 0.0) << true;
    QTest::newRow("d_t 5 m") << nearTransmitter(-3.0, 4.0) << true;
    QTest::newRow("d_r 0") << nearReceiver(0.0, 0.0) << false;
    QTest::newRow("d_r 0.5 m") << nearReceiver(-0.4, 0.3) << false;
    QTest::newRow("d_r 0.999 m") << nearReceiver(0.999, 0.0) << false;
    QTest::newRow("d_r 1.001 m") << nearReceiver(0.0, 1.001) << true;
    QTest::newRow("d_r 5 m") << nearReceiver(3.0, -4.0) << true;

    GeometrySpec both = base; // receiver on the transmitter, target on both
    both.rxPos = base.txPos;
    both.target = {base.txPos[0] + 0.1, base.txPos[1], 10.0, 10.0};
    QTest::newRow("d_t and d_r 0.1 m") << both << false;

    GeometrySpec nan = base;
    nan.target = {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0};
    QTest::newRow("NaN target") << nan << false;
}

void TestDelayDopplerModel::channelsCloserThanOneMetreAreExcluded()
{
    QFETCH(GeometrySpec, spec);
    QFETCH(bool, usable);
    const ChannelRadar radar = paperRadar();
    const Vec4 x = targetOf(spec);
    const ChannelGeometry geometry = channelGeometryOf(spec);
    for (MeasurementKind kind : {MeasurementKind::Delay, MeasurementKind::Tdoa}) {
        const ChannelEvaluation ch = evaluateChannel(radar, x, geometry, kind);
        QCOMPARE(ch.usable, usable);
        Mat4 phi = Mat4::Identity();
        QCOMPARE(addChannelInformation(radar, x, geometry, phi), usable);
        if (!usable)
            QCOMPARE(phi, Mat4::Identity().eval()); // untouched
        if (usable) {
            QVERIFY(ch.z.allFinite() && ch.H.allFinite() && ch.rDiag.allFinite());
            QVERIFY(ch.rDiag.minCoeff() > 0.0);
            continue;
        }
        // Nothing else is set, and the sensitivity of an excluded channel is zero.
        QCOMPARE(ch.z, Vec2::Zero().eval());
        QCOMPARE(ch.H, Mat24::Zero().eval());
        QCOMPARE(ch.rDiag, Vec2::Zero().eval());
        const ChannelSensitivity s = channelSensitivity(radar, x, geometry, ch, Vec2(100.0, 0.0), Vec2(0.0, 100.0));
        QCOMPARE(s.dH, Mat24::Zero().eval());
        QCOMPARE(s.dRDiag, Vec2::Zero().eval());
    }
}

QTEST_GUILESS_MAIN(TestDelayDopplerModel)
#include "tst_delaydopplermodel.moc"
