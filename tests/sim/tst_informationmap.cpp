// The information overlay's values against an independent derivation: the predicted covariance
// formed here by hand, the channels' information from evaluateChannel and channelInformation,
// the receivers flown one step straight on, the moved receiver put at the cell's centre with its
// velocity, and sum_t w_t ln det(P_t^-1 + sum Phi).
#include "TestSupport.h"
#include "radar/DelayDopplerModel.h"
#include "radar/RadarEquation.h"
#include "sim/InformationMap.h"
#include "sim/Simulation.h"

#include <Eigen/LU>
#include <QtTest>

#include <cmath>

using namespace msts;

namespace {

StepRecord stepOf(const Scenario &s, int k)
{
    Simulation sim(s, 0, s.policy.name);
    StepRecord record = sim.initialRecord();
    for (int i = 0; i < k; ++i)
        record = sim.step();
    return record;
}

// The value with receiver `moved` at `cellM` (the others one step straight on), by hand.
double expectedValue(const Scenario &s, const StepRecord &record, int moved, const Vec2 &cellM)
{
    const double dt = s.time.stepS;
    Mat4 A = Mat4::Identity();
    A(0, 2) = A(1, 3) = dt;
    const int M = static_cast<int>(s.transmitters.size());
    const double nextTimeS = (record.step + 1) * dt;
    double value = 0.0;
    for (std::size_t t = 0; t < s.targets.size(); ++t) {
        const Vec4 x = A * record.tracks[t].estimate;
        const Mat4 P = A * record.tracks[t].covariance * A.transpose() + Mat4(s.filter.processNoise.asDiagonal());
        Mat4 information = P.inverse();
        for (std::size_t i = 0; i < s.receivers.size(); ++i)
            for (int j = 0; j < M; ++j) {
                const PlatformRecord &rx = record.platforms[M + i];
                ChannelGeometry g;
                g.transmitterPositionM = s.transmitters[j].positionM + nextTimeS * s.transmitters[j].velocityMps;
                g.transmitterVelocityMps = s.transmitters[j].velocityMps;
                g.receiverPositionM = static_cast<int>(i) == moved ? cellM : Vec2(rx.positionM + dt * rx.velocityMps);
                g.receiverVelocityMps = rx.velocityMps;
                const ChannelEvaluation ch =
                    evaluateChannel(makeChannelRadar(s.transmitters[j], s.receivers[i], s.targets[t], s), x, g);
                if (ch.usable)
                    information += channelInformation(ch);
            }
        value += s.targets[t].weight * std::log(information.determinant());
    }
    return value;
}

bool close(double actual, double expected)
{
    return std::abs(actual - expected) <= 1e-9 * std::max(1.0, std::abs(expected));
}

} // namespace

class TestInformationMap : public QObject {
    Q_OBJECT

  private slots:
    void cellsAgainstHandDerivation_data();
    void cellsAgainstHandDerivation();
    void gridLayout();
    void badRequestsGiveAnEmptyMap();
};

void TestInformationMap::cellsAgainstHandDerivation_data()
{
    QTest::addColumn<int>("targets");
    QTest::addColumn<int>("moved");
    QTest::addColumn<int>("step");
    QTest::newRow("paper, UAV 1, step 40") << 1 << 0 << 40;
    QTest::newRow("paper, UAV 2, step 0") << 1 << 1 << 0;
    QTest::newRow("two weighted targets, UAV 2, step 25") << 2 << 1 << 25;
}

void TestInformationMap::cellsAgainstHandDerivation()
{
    QFETCH(int, targets);
    QFETCH(int, moved);
    QFETCH(int, step);
    Scenario s = test::paperScenario();
    s.time.durationS = 100.0;
    if (targets == 2) {
        Target second = s.targets.front();
        second.name = "Second";
        second.positionM = Vec2(8000.0, 42000.0);
        second.headingDeg = 120.0;
        second.weight = 2.5;
        s.targets.push_back(second);
    }
    const StepRecord record = stepOf(s, step);
    const int M = static_cast<int>(s.transmitters.size());
    const PlatformRecord &rx = record.platforms[M + moved];
    InformationMapSpec spec;
    spec.receiver = moved;
    spec.centreM = rx.positionM + s.time.stepS * rx.velocityMps; // where it flies straight on
    spec.halfWidthM = 3000.0;
    spec.cells = 5; // odd: the centre cell is centred on spec.centreM
    const InformationMap map = informationMap(s, record, spec);
    QCOMPARE(map.cells, 5);
    QCOMPARE(map.cellM, 1200.0);
    for (const auto &[column, row] : {std::pair{2, 2}, std::pair{0, 0}, std::pair{4, 1}, std::pair{3, 4}}) {
        const Vec2 cell = map.cellCentreM(column, row);
        const double expected = expectedValue(s, record, moved, cell);
        QVERIFY2(close(map.at(column, row), expected), qPrintable(QStringLiteral("cell (%1, %2): %3 against %4")
                                                                      .arg(column)
                                                                      .arg(row)
                                                                      .arg(map.at(column, row), 0, 'g', 17)
                                                                      .arg(expected, 0, 'g', 17)));
    }
    QVERIFY(map.minValue <= map.at(2, 2) && map.at(2, 2) <= map.maxValue && map.minValue < map.maxValue);
}

void TestInformationMap::gridLayout()
{
    const Scenario s = test::paperScenario();
    const StepRecord record = stepOf(s, 3);
    InformationMapSpec spec;
    spec.centreM = Vec2(1000.0, 2000.0);
    spec.halfWidthM = 4000.0;
    spec.cells = 4;
    const InformationMap map = informationMap(s, record, spec);
    QCOMPARE(map.values.size(), std::size_t(16));
    QCOMPARE(map.cellCentreM(0, 0), Vec2(-2000.0, -1000.0)); // south-west cell: centre - 4 km + 1 km
    QCOMPARE(map.cellCentreM(3, 3), Vec2(4000.0, 5000.0));
    const InformationMapSpec fitted = defaultInformationMapSpec(record, 1);
    QCOMPARE(fitted.centreM, positionOf(record.tracks[0].estimate));
    double farthest = 0.0;
    for (const PlatformRecord &p : record.platforms)
        farthest = std::max(farthest, (p.positionM - fitted.centreM).norm());
    QCOMPARE(fitted.halfWidthM, 1.2 * farthest); // the paper's UAVs are ~30-50 km from the target
}

void TestInformationMap::badRequestsGiveAnEmptyMap()
{
    const Scenario s = test::paperScenario();
    const StepRecord record = stepOf(s, 1);
    InformationMapSpec spec;
    spec.receiver = 7;
    QVERIFY(informationMap(s, record, spec).values.empty());
    spec.receiver = 0;
    spec.cells = 0;
    QVERIFY(informationMap(s, record, spec).values.empty());
    StepRecord other = record;
    other.tracks.clear();
    spec.cells = 3;
    QVERIFY(informationMap(s, other, spec).values.empty());
}

QTEST_APPLESS_MAIN(TestInformationMap)
#include "tst_informationmap.moc"
