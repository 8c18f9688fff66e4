// TrackHealth (core/sim/TrackHealth): a track is diverged from the step its error leaves the
// threshold, for good; overconfident while the last 20 steps' mean NEES lies above the 99.5%
// point of chi-square(80) / 20 (116.321 / 20 from the tables); a consistent filter's NEES
// (chi-square(4) draws) is flagged about as rarely as the band promises.
#include "sim/TrackHealth.h"

#include <QtTest>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace msts;

namespace {

TrackRecord record(double positionErrorM, double nees)
{
    TrackRecord r;
    r.positionErrorM = positionErrorM;
    r.nees = nees;
    return r;
}

} // namespace

class TestTrackHealth : public QObject {
    Q_OBJECT

private slots:
    void bandIsTheChiSquareTables();
    void divergedFromTheStepTheErrorLeavesTheThreshold();
    void aNonFiniteErrorIsDiverged();
    void overconfidentWhileTheWindowIsAboveTheBand();
    void aConsistentFilterIsRarelyFlagged();
    void worstTrackPrefersDivergedThenOverconfident();
};

void TestTrackHealth::bandIsTheChiSquareTables()
{
    // chi-square with 80 degrees of freedom: 0.5% point 51.172, 99.5% point 116.321.
    QVERIFY(std::abs(TrackHealth::neesBandLow() - 51.172 / 20.0) < 1e-3);
    QVERIFY(std::abs(TrackHealth::neesBandHigh() - 116.321 / 20.0) < 1e-3);
}

void TestTrackHealth::divergedFromTheStepTheErrorLeavesTheThreshold()
{
    TrackHealth h(5000.0);
    h.add(1.0, record(4000.0, 4.0));
    h.add(2.0, record(5000.0, 4.0)); // at the threshold: still tracking
    QCOMPARE(h.state(), TrackState::Tracking);
    QVERIFY(!h.divergedAtS());
    h.add(3.0, record(12000.0, 4.0));
    QCOMPARE(h.state(), TrackState::Diverged);
    QCOMPARE(*h.divergedAtS(), 3.0);
    QCOMPARE(h.errorWhenDivergedM(), 12000.0);
    h.add(4.0, record(100.0, 4.0)); // back near the target: the run still counts as diverged
    QCOMPARE(h.state(), TrackState::Diverged);
    QCOMPARE(*h.divergedAtS(), 3.0);
    QCOMPARE(h.positionErrorM(), 100.0);
}

void TestTrackHealth::aNonFiniteErrorIsDiverged()
{
    TrackHealth h(5000.0);
    h.add(1.0, record(std::numeric_limits<double>::quiet_NaN(), 4.0));
    QCOMPARE(h.state(), TrackState::Diverged);
}

void TestTrackHealth::overconfidentWhileTheWindowIsAboveTheBand()
{
    TrackHealth h(5000.0);
    for (int k = 1; k < TrackHealth::kWindowSteps; ++k)
        h.add(k, record(10.0, 30.0));
    QCOMPARE(h.state(), TrackState::Tracking); // the window is not full yet
    QVERIFY(std::isnan(h.windowMeanNees()));
    h.add(20.0, record(10.0, 30.0));
    QCOMPARE(h.windowMeanNees(), 30.0);
    QCOMPARE(h.state(), TrackState::Overconfident);
    for (int k = 21; k <= 40; ++k)
        h.add(k, record(10.0, 4.0));
    QCOMPARE(h.windowMeanNees(), 4.0);
    QCOMPARE(h.state(), TrackState::Tracking);
    h.add(41.0, record(10.0, std::numeric_limits<double>::infinity()));
    QCOMPARE(h.state(), TrackState::Overconfident);
    for (int k = 42; k <= 61; ++k)
        h.add(k, record(10.0, 0.01)); // cautious, far below the band: not flagged
    QCOMPARE(h.state(), TrackState::Tracking);
}

void TestTrackHealth::aConsistentFilterIsRarelyFlagged()
{
    std::mt19937_64 random(7);
    std::normal_distribution<double> normal;
    TrackHealth h(5000.0);
    int flagged = 0;
    const int steps = 20000;
    for (int k = 1; k <= steps; ++k) {
        double chi = 0.0;
        for (int s = 0; s < 4; ++s) {
            const double z = normal(random);
            chi += z * z;
        }
        h.add(k, record(10.0, chi));
        flagged += h.state() == TrackState::Overconfident ? 1 : 0;
    }
    // 0.5% of the windows lie above the band; overlapping windows make the count lumpy.
    const double fraction = static_cast<double>(flagged) / steps;
    QVERIFY2(fraction < 0.015, qPrintable(QString::number(fraction)));
}

void TestTrackHealth::worstTrackPrefersDivergedThenOverconfident()
{
    std::vector<TrackHealth> tracks(3, TrackHealth(5000.0));
    for (int k = 1; k <= TrackHealth::kWindowSteps; ++k) {
        tracks[0].add(k, record(300.0, 4.0));
        tracks[1].add(k, record(100.0, 30.0)); // overconfident
        tracks[2].add(k, record(200.0, 4.0));
    }
    QCOMPARE(worstTrack(tracks), std::size_t(1));
    tracks[2].add(21.0, record(9000.0, 4.0)); // diverged
    QCOMPARE(worstTrack(tracks), std::size_t(2));
    std::vector<TrackHealth> calm(2, TrackHealth(5000.0));
    calm[0].add(1.0, record(10.0, 4.0));
    calm[1].add(1.0, record(20.0, 4.0));
    QCOMPARE(worstTrack(calm), std::size_t(1)); // the larger error among equals
    QCOMPARE(worstTrack(std::vector<TrackHealth>{}), std::size_t(0));
}

QTEST_GUILESS_MAIN(TestTrackHealth)
#include "tst_trackhealth.moc"
