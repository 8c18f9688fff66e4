// Scenario equality (model/Scenario.h): every field takes part, exactly, and a scenario survives
// a save/load round trip equal to itself.
#include "TestSupport.h"
#include "policy/PolicyRegistry.h"

#include "scenario/ScenarioIo.h"

#include <QDir>
#include <QTest>

#include <cmath>
#include <functional>

using namespace msts;

Q_DECLARE_METATYPE(std::function<void(Scenario &)>)

class TestScenario : public QObject {
    Q_OBJECT

private slots:
    void copiesAreEqual()
    {
        const Scenario a = test::paperScenario();
        const Scenario b = a;
        QVERIFY(a == b);
        QVERIFY(!(a != b));
    }

    void everyFieldCounts_data()
    {
        using Edit = std::function<void(Scenario &)>;
        QTest::addColumn<Edit>("edit");
        const auto row = [](const char *name, Edit edit) { QTest::newRow(name) << edit; };
        row("name", [](Scenario &s) { s.name.push_back('x'); });
        row("description", [](Scenario &s) { s.description.push_back('d'); });
        row("seed", [](Scenario &s) { ++s.seed; });
        row("time.step_s", [](Scenario &s) { s.time.stepS = 0.5; });
        row("time.duration_s", [](Scenario &s) { s.time.durationS += 1.0; });
        row("noise_temperature_k", [](Scenario &s) { s.noiseTemperatureK = 300.0; });
        row("measurement.kind", [](Scenario &s) { s.measurement.kind = MeasurementKind::Tdoa; });
        row("measurement.noise", [](Scenario &s) { s.measurement.noise = false; });
        row("measurement.floor_delay_s", [](Scenario &s) { s.measurement.floorDelayS = 1e-9; });
        row("measurement.floor_doppler_hz", [](Scenario &s) { s.measurement.floorDopplerHz = 1.0; });
        row("transmitters[0].name", [](Scenario &s) { s.transmitters[0].name.push_back('x'); });
        row("transmitters[0].position_m", [](Scenario &s) { s.transmitters[0].positionM.y() = 1.0; });
        row("transmitters[0].velocity_mps", [](Scenario &s) { s.transmitters[0].velocityMps.x() = 1.0; });
        row("transmitters[0].avg_power_w", [](Scenario &s) { s.transmitters[0].avgPowerW = 16.0; });
        row("transmitters[0].carrier_hz", [](Scenario &s) { s.transmitters[0].carrierHz = 9e9; });
        row("transmitters[0].gain_db", [](Scenario &s) { s.transmitters[0].gainDb = 41.0; });
        row("transmitters[0].pulses", [](Scenario &s) { s.transmitters[0].pulses = 32; });
        row("transmitters[0].ipp_s", [](Scenario &s) { s.transmitters[0].ippS = 0.002; });
        row("transmitters[0].pulse_alpha_per_s", [](Scenario &s) { s.transmitters[0].pulseAlphaPerS = 2e5; });
        row("transmitters[0].losses_db", [](Scenario &s) { s.transmitters[0].lossesDb = 1.0; });
        row("receivers[1].name", [](Scenario &s) { s.receivers[1].name.push_back('x'); });
        row("receivers[1].position_m", [](Scenario &s) { s.receivers[1].positionM.x() += 1.0; });
        row("receivers[1].heading_deg", [](Scenario &s) { s.receivers[1].headingDeg = 1.0; });
        row("receivers[1].speed_mps", [](Scenario &s) { s.receivers[1].speedMps = 90.0; });
        row("receivers[1].max_turn_deg_per_step", [](Scenario &s) { s.receivers[1].maxTurnDegPerStep = 10.0; });
        row("receivers[1].gain_db", [](Scenario &s) { s.receivers[1].gainDb = 31.0; });
        row("receivers[1].noise_figure_db", [](Scenario &s) { s.receivers[1].noiseFigureDb = 6.0; });
        row("receivers[1].mobile", [](Scenario &s) { s.receivers[1].mobile = false; });
        row("receivers removed", [](Scenario &s) { s.receivers.pop_back(); });
        row("targets[0].name", [](Scenario &s) { s.targets[0].name.push_back('x'); });
        row("targets[0].position_m", [](Scenario &s) { s.targets[0].positionM.y() -= 1.0; });
        row("targets[0].speed_mps", [](Scenario &s) { s.targets[0].speedMps = 99.0; });
        row("targets[0].heading_deg", [](Scenario &s) { s.targets[0].headingDeg = 80.0; });
        row("targets[0].rcs_m2", [](Scenario &s) { s.targets[0].rcsM2 = 50.0; });
        row("targets[0].process_noise", [](Scenario &s) { s.targets[0].processNoise(3) = 4.0; });
        row("targets[0].weight", [](Scenario &s) { s.targets[0].weight = 2.0; });
        row("targets[0].initial_estimate", [](Scenario &s) { s.targets[0].initialEstimate = InitialEstimate{}; });
        row("targets added", [](Scenario &s) { s.targets.push_back(s.targets[0]); });
        row("filter.process_noise", [](Scenario &s) { s.filter.processNoise(0) = 40.0; });
        row("filter.initial_covariance", [](Scenario &s) { s.filter.initialCovariance(2) = 2.0; });
        row("filter.initial_estimate.kind", [](Scenario &s) { s.filter.initialEstimate.kind = InitialEstimateKind::Perturbed; });
        row("filter.initial_estimate.value", [](Scenario &s) { s.filter.initialEstimate.value(1) = 1.0; });
        row("policy.name", [](Scenario &s) { s.policy.name = "ecm"; });
        row("policy.ecm_weights", [](Scenario &s) { s.policy.ecmWeights(1) = 0.5; });
        row("policy.solver", [](Scenario &s) { s.policy.solver = SolverKind::Grid; });
        row("policy.grid_points", [](Scenario &s) { s.policy.gridPoints = 42; });
        row("policy.mia_samples", [](Scenario &s) { s.policy.miaSamples = 12; });
        row("policy.standoff_m", [](Scenario &s) { s.policy.standoffM = 2000.0; });
        row("policy.horizon_steps", [](Scenario &s) { s.policy.horizonSteps = 2; });
        row("divergence_m", [](Scenario &s) { s.divergenceM = 6000.0; });
        row("one ulp", [](Scenario &s) { s.targets[0].speedMps = std::nextafter(s.targets[0].speedMps, 1e9); });
    }

    void everyFieldCounts()
    {
        QFETCH(std::function<void(Scenario &)>, edit);
        const Scenario original = test::paperScenario();
        Scenario edited = original;
        edit(edited);
        QVERIFY(!(edited == original));
        QVERIFY(!(original == edited));
        QVERIFY(edited != original);
    }

    // Every shipped scenario, saved and loaded again, equals itself: what the writer leaves out
    // (defaults, the resolved name) the reader restores exactly.
    void shippedScenariosRoundTrip_data()
    {
        QTest::addColumn<QString>("path");
        const QDir dir(QStringLiteral(MSTS_SOURCE_DIR "/scenarios"));
        for (const QString &file : dir.entryList({QStringLiteral("*.msts.json")}, QDir::Files, QDir::Name))
            QTest::newRow(qPrintable(file)) << dir.filePath(file);
        QVERIFY(dir.entryList({QStringLiteral("*.msts.json")}).size() >= 5);
    }

    void shippedScenariosRoundTrip()
    {
        QFETCH(QString, path);
        const ScenarioLoadResult loaded = loadScenarioFile(path.toStdString(), policyNames());
        QVERIFY(loaded.ok());
        const ScenarioLoadResult again =
            parseScenario(serializeScenario(*loaded.scenario), "round-trip.msts.json", policyNames());
        QVERIFY(again.ok());
        QVERIFY(*again.scenario == *loaded.scenario);
    }
};

QTEST_GUILESS_MAIN(TestScenario)
#include "tst_scenario.moc"
