// Scenario files (core/scenario/ScenarioIo): every file in scenarios/ loads, save/load round trips,
// valid edits load, and --set overrides work and are reported as --set. (The validation rules:
// tst_scenarioerrors; streams, sizes and counts at their limits: tst_scenariolimits.)
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"
#include "ScenarioIoTestSupport.h"

#include <QDir>
#include <QFileInfo>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace msts;
using namespace msts::test;

namespace {

QString sourceDir() { return QStringLiteral(MSTS_SOURCE_DIR); }

QJsonObject exampleObject() { return QJsonDocument::fromJson(kExample).object(); }

QJsonValue valueAt(const QJsonValue &node, const QString &path)
{
    if (path.isEmpty())
        return node;
    const auto [head, rest] = splitPath(path);
    if (head.startsWith(u'['))
        return valueAt(node.toArray().at(head.mid(1, head.size() - 2).toLongLong()), rest);
    return valueAt(node.toObject().value(head), rest);
}

} // namespace

class TestScenarioIo : public QObject {
    Q_OBJECT

private slots:
    void scenarioFilesLoad_data();
    void scenarioFilesLoad();
    void paperScenarioMatchesModel();
    void standoffScenarioDiffersOnlyInStandoff();
    void floorsScenarioDiffersOnlyInFloors();
    void exampleIsValid();
    void defaultsAreFilledIn();
    void roundTrip_data();
    void roundTrip();
    void roundTripOfScenarioBuiltInCode();
    void serializedLayout();
    void saveAndLoadFile();
    void saveToUnwritablePath();
    void loadUnreadableFile();
    void validEdits_data();
    void validEdits();
    void overrides_data();
    void overrides();
    void overrideCreatesSection();
    void badOverrides_data();
    void badOverrides();
    void fileAndOverrideErrorsTogether();
    void knownPolicies();
};

void TestScenarioIo::scenarioFilesLoad_data()
{
    QTest::addColumn<QString>("path");
    const QDir dir(sourceDir() + "/scenarios");
    const QStringList files = dir.entryList({QStringLiteral("*.msts.json")}, QDir::Files, QDir::Name);
    QVERIFY2(files.size() >= 5, qPrintable("too few scenarios in " + dir.path()));
    for (const QString &f : files)
        QTest::newRow(qPrintable(f)) << dir.filePath(f);
}

void TestScenarioIo::scenarioFilesLoad()
{
    QFETCH(QString, path);
    const ScenarioLoadResult r = loadScenarioFile(path.toStdString(), policyNames());
    QVERIFY2(r.ok(), qPrintable(allMessages(r)));
    QVERIFY(r.errors.empty());
    const Scenario &s = *r.scenario;
    // Each file is named after itself and says what it is.
    QCOMPARE(QString::fromStdString(s.name) + ".msts.json", QFileInfo(path).fileName());
    QVERIFY(!s.description.empty());
    QVERIFY(!s.transmitters.empty() && !s.receivers.empty() && !s.targets.empty());
}

void TestScenarioIo::paperScenarioMatchesModel()
{
    const ScenarioLoadResult r =
        loadScenarioFile((sourceDir() + "/scenarios/paper-2010.msts.json").toStdString(), policyNames());
    QVERIFY2(r.ok(), qPrintable(allMessages(r)));
    const Scenario &s = *r.scenario;
    QCOMPARE(s.seed, std::uint64_t(1));
    QCOMPARE(s.time.stepS, 1.0);
    QCOMPARE(s.time.durationS, 1500.0);
    QCOMPARE(s.time.steps(), 1500);
    QCOMPARE(s.noiseTemperatureK, 290.0);
    QCOMPARE(s.measurement.kind, MeasurementKind::Delay);
    QVERIFY(s.measurement.noise);
    QCOMPARE(s.transmitters.size(), std::size_t(1));
    const Transmitter &tx = s.transmitters[0];
    QCOMPARE(tx.name, std::string("Base"));
    QCOMPARE(tx.positionM, Vec2(0, 0));
    QVERIFY(!tx.isMoving());
    QCOMPARE(tx.avgPowerW, 15.0);
    QCOMPARE(tx.carrierHz, 10e9);
    QCOMPARE(tx.gainDb, 40.0);
    QCOMPARE(tx.pulses, 31);
    QCOMPARE(tx.ippS, 0.001);
    QCOMPARE(tx.pulseAlphaPerS, 1e5);
    QCOMPARE(tx.lossesDb, 0.0);
    QCOMPARE(s.receivers.size(), std::size_t(2));
    QCOMPARE(s.receivers[0].name, std::string("UAV 1"));
    QCOMPARE(s.receivers[0].positionM, Vec2(10000, 20000));
    QCOMPARE(s.receivers[1].name, std::string("UAV 2"));
    QCOMPARE(s.receivers[1].positionM, Vec2(10000, 10000));
    for (const Receiver &rx : s.receivers) {
        QCOMPARE(rx.headingDeg, 0.0);
        QCOMPARE(rx.speedMps, 113.13708498984761); // exactly 80 sqrt(2) as printed
        QCOMPARE(rx.speedMps, 80.0 * std::sqrt(2.0));
        QCOMPARE(rx.maxTurnDegPerStep, 20.0);
        QCOMPARE(rx.gainDb, 30.0);
        QCOMPARE(rx.noiseFigureDb, 5.0);
        QVERIFY(rx.mobile);
    }
    QCOMPARE(s.targets.size(), std::size_t(1));
    const Target &t = s.targets[0];
    QCOMPARE(t.positionM, Vec2(0, 50000));
    QCOMPARE(t.speedMps, 100.0);
    QCOMPARE(t.headingDeg, 85.0);
    QCOMPARE(t.rcsM2, 100.0);
    QCOMPARE(t.processNoise, Vec4(50, 50, 3, 3));
    QCOMPARE(t.weight, 1.0);
    QVERIFY(!t.initialEstimate.has_value());
    QCOMPARE(s.filter.processNoise, Vec4(50, 50, 3, 3));
    QCOMPARE(s.filter.initialCovariance, Vec4(1, 1, 1, 1));
    QCOMPARE(s.filter.initialEstimate.kind, InitialEstimateKind::Truth);
    QCOMPARE(s.policy.name, std::string("mia"));
    QCOMPARE(s.policy.solver, SolverKind::Auto);
    QCOMPARE(s.resolvedSolver(), SolverKind::Grid);
    QCOMPARE(s.policy.gridPoints, 41);
    QCOMPARE(s.policy.miaSamples, 0);
    QCOMPARE(s.policy.resolvedMiaSamples(1), 10);
    QCOMPARE(s.policy.standoffM, 0.0);
    QCOMPARE(s.policy.horizonSteps, 1);
    QCOMPARE(s.divergenceM, 5000.0);
}

void TestScenarioIo::standoffScenarioDiffersOnlyInStandoff()
{
    const auto paper = loadScenarioFile((sourceDir() + "/scenarios/paper-2010.msts.json").toStdString(), policyNames());
    const auto standoff =
        loadScenarioFile((sourceDir() + "/scenarios/paper-2010-standoff.msts.json").toStdString(), policyNames());
    QVERIFY2(paper.ok() && standoff.ok(), qPrintable(allMessages(paper) + allMessages(standoff)));
    QCOMPARE(standoff.scenario->policy.standoffM, 2000.0);
    Scenario s = *standoff.scenario;
    s.policy.standoffM = 0.0;
    s.name = paper.scenario->name;
    s.description = paper.scenario->description;
    QCOMPARE(scenarioToJson(s), scenarioToJson(*paper.scenario));
}

void TestScenarioIo::floorsScenarioDiffersOnlyInFloors()
{
    const auto standoff =
        loadScenarioFile((sourceDir() + "/scenarios/paper-2010-standoff.msts.json").toStdString(), policyNames());
    const auto floors =
        loadScenarioFile((sourceDir() + "/scenarios/paper-2010-floors.msts.json").toStdString(), policyNames());
    QVERIFY2(standoff.ok() && floors.ok(), qPrintable(allMessages(standoff) + allMessages(floors)));
    // 1 m of range sum is 1 / 299792458 s of delay; 1 cm/s of range-sum rate at 10 GHz
    // (wavelength 0.0299792458 m) is 0.01 / 0.0299792458 Hz of Doppler.
    QCOMPARE(floors.scenario->measurement.floorDelayS, 1.0 / 299792458.0);
    QCOMPARE(floors.scenario->measurement.floorDopplerHz, 0.01 / 0.0299792458);
    Scenario s = *floors.scenario;
    s.measurement.floorDelayS = 0.0;
    s.measurement.floorDopplerHz = 0.0;
    s.name = standoff.scenario->name;
    s.description = standoff.scenario->description;
    QCOMPARE(scenarioToJson(s), scenarioToJson(*standoff.scenario));
}

void TestScenarioIo::exampleIsValid()
{
    const ScenarioLoadResult r = parseScenario(kExample, kSource, policyNames());
    QVERIFY2(r.ok(), qPrintable(allMessages(r)));
    // The example's values, resolved, are exactly the file's.
    const auto file = loadScenarioFile((sourceDir() + "/scenarios/paper-2010.msts.json").toStdString(), policyNames());
    QVERIFY(file.ok());
    Scenario s = *r.scenario;
    s.description = file.scenario->description;
    QCOMPARE(scenarioToJson(s), scenarioToJson(*file.scenario));
}

void TestScenarioIo::defaultsAreFilledIn()
{
    const ScenarioLoadResult r = parseScenario(kMinimal, "dir/minimal.msts.json", policyNames());
    QVERIFY2(r.ok(), qPrintable(allMessages(r)));
    const Scenario &s = *r.scenario;
    QCOMPARE(s.name, std::string("minimal")); // the file name without .msts.json
    const Scenario defaults;
    QCOMPARE(s.seed, defaults.seed);
    QCOMPARE(s.time.stepS, defaults.time.stepS);
    QCOMPARE(s.time.durationS, defaults.time.durationS);
    QCOMPARE(s.noiseTemperatureK, defaults.noiseTemperatureK);
    QCOMPARE(s.policy.name, defaults.policy.name);
    QCOMPARE(s.divergenceM, defaults.divergenceM);
    const Receiver rx;
    QCOMPARE(s.receivers[0].speedMps, rx.speedMps);
    QCOMPARE(s.receivers[0].mobile, rx.mobile);
    const Transmitter tx;
    QCOMPARE(s.transmitters[0].carrierHz, tx.carrierHz);
    QCOMPARE(s.transmitters[0].pulses, tx.pulses);

    // Every key of the FORMATS.md example is written, also for a minimal file.
    const QJsonObject resolved = scenarioToJson(s);
    const QJsonObject example = exampleObject();
    QCOMPARE(resolved.keys(), example.keys());
    for (const char *section : {"time", "environment", "measurement", "filter", "policy", "metrics"})
        QCOMPARE(resolved.value(QLatin1StringView(section)).toObject().keys(),
                 example.value(QLatin1StringView(section)).toObject().keys());
    const auto first = [](const QJsonObject &o, const char *list) {
        return o.value(QLatin1StringView(list)).toArray().at(0).toObject().keys();
    };
    for (const char *list : {"transmitters", "receivers", "targets"})
        QCOMPARE(first(resolved, list), first(example, list));
}

void TestScenarioIo::roundTrip_data()
{
    QTest::addColumn<QByteArray>("document");
    const QDir dir(sourceDir() + "/scenarios");
    for (const QString &f : dir.entryList({QStringLiteral("*.msts.json")}, QDir::Files, QDir::Name)) {
        QFile file(dir.filePath(f));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QTest::newRow(qPrintable(f)) << file.readAll();
    }
    QTest::newRow("minimal") << kMinimal;
    QTest::newRow("explicit estimates") << editedDocument(
        kExample, {"targets[0].initial_estimate=[1.5, -2.25, 99.9, 8.7155742747658174]",
                   "filter.initial_estimate=\"perturbed\"", "policy.mia_samples=17", "measurement.kind=\"tdoa\"",
                   "measurement.noise=false", "policy.solver=\"quasi-newton\"", "seed=9007199254740991"});
}

void TestScenarioIo::roundTrip()
{
    QFETCH(QByteArray, document);
    const ScenarioLoadResult first = parseScenario(document, kSource, policyNames());
    QVERIFY2(first.ok(), qPrintable(allMessages(first)));
    const QByteArray saved = serializeScenario(*first.scenario);
    const ScenarioLoadResult second = parseScenario(saved, kSource, policyNames());
    QVERIFY2(second.ok(), qPrintable(allMessages(second) + "\n" + QString::fromUtf8(saved)));
    QCOMPARE(scenarioToJson(*second.scenario), scenarioToJson(*first.scenario));
    QCOMPARE(serializeScenario(*second.scenario), saved);
    QCOMPARE(second.scenario->receivers[0].speedMps, first.scenario->receivers[0].speedMps);
    QCOMPARE(second.scenario->seed, first.scenario->seed);
}

void TestScenarioIo::roundTripOfScenarioBuiltInCode()
{
    Scenario s;
    s.name = std::string("built in code");
    s.description = std::string("quotes \" and backslashes \\ and a tab\t and unicode \xc3\xa9");
    s.seed = 9007199254740991ULL; // 2^53 - 1
    s.time = {0.1, 150.0};
    s.transmitters.emplace_back();
    s.transmitters[0].name = std::string("Tx");
    s.transmitters[0].velocityMps = Vec2(0.1 + 0.2, -1.0 / 3.0);
    s.transmitters[0].carrierHz = 9.999999999e9;
    s.receivers.emplace_back();
    s.receivers[0].name = std::string("Rx");
    s.receivers[0].positionM = Vec2(1e-7, -9999999.999999);
    s.receivers[0].headingDeg = -179.99999999999997;
    s.receivers[0].speedMps = 113.13708498984761;
    s.receivers.emplace_back();
    s.receivers[1].name = std::string("Fixed");
    s.receivers[1].mobile = false;
    s.receivers[1].speedMps = 0.0;
    s.targets.emplace_back();
    s.targets[0].name = std::string("T");
    s.targets[0].weight = 2.0 / 3.0;
    s.targets[0].initialEstimate = InitialEstimate{InitialEstimateKind::Explicit, Vec4(1e-300, 2, 3, 4)};
    s.measurement.floorDelayS = 5e-324; // the smallest double
    s.filter.initialEstimate.kind = InitialEstimateKind::Perturbed;
    s.policy.miaSamples = 1000;
    s.policy.solver = SolverKind::Grid;
    s.policy.ecmWeights = Vec4(0, 0, 0, 1e-12);

    const QByteArray saved = serializeScenario(s);
    const ScenarioLoadResult r = parseScenario(saved, kSource, policyNames());
    QVERIFY2(r.ok(), qPrintable(allMessages(r) + "\n" + QString::fromUtf8(saved)));
    const Scenario &t = *r.scenario;
    QCOMPARE(scenarioToJson(t), scenarioToJson(s));
    QCOMPARE(t.name, s.name);
    QCOMPARE(t.description, s.description);
    QCOMPARE(t.seed, s.seed);
    QCOMPARE(t.time.stepS, 0.1);
    QCOMPARE(t.time.steps(), 1500);
    QCOMPARE(t.transmitters[0].velocityMps, s.transmitters[0].velocityMps); // bit-exact
    QCOMPARE(t.transmitters[0].carrierHz, s.transmitters[0].carrierHz);
    QCOMPARE(t.receivers[0].positionM, s.receivers[0].positionM);
    QCOMPARE(t.receivers[0].headingDeg, s.receivers[0].headingDeg);
    QCOMPARE(t.receivers[0].speedMps, 113.13708498984761);
    QVERIFY(!t.receivers[1].mobile);
    QCOMPARE(t.targets[0].weight, s.targets[0].weight);
    QVERIFY(t.targets[0].initialEstimate.has_value());
    QCOMPARE(t.targets[0].initialEstimate->kind, InitialEstimateKind::Explicit);
    QCOMPARE(t.targets[0].initialEstimate->value, Vec4(1e-300, 2, 3, 4));
    QCOMPARE(t.measurement.floorDelayS, 5e-324);
    QCOMPARE(t.filter.initialEstimate.kind, InitialEstimateKind::Perturbed);
    QCOMPARE(t.policy.miaSamples, 1000);
    QCOMPARE(t.policy.solver, SolverKind::Grid);
    QCOMPARE(t.policy.ecmWeights, s.policy.ecmWeights);
}

void TestScenarioIo::serializedLayout()
{
    const ScenarioLoadResult r = parseScenario(kExample, kSource, policyNames());
    QVERIFY(r.ok());
    const QString text = QString::fromUtf8(serializeScenario(*r.scenario));
    QVERIFY2(text.startsWith("{\n  \"format\": \"msts-scenario\",\n  \"version\": 1,\n  \"name\": \"paper-2010\",\n"),
             qPrintable(text));
    QVERIFY(text.endsWith("}\n"));
    QVERIFY(text.contains("\"position_m\": [10000, 20000]"));
    QVERIFY(text.contains("\"speed_mps\": 113.13708498984761"));
    QVERIFY(text.contains("\"carrier_hz\": 10000000000"));
    QVERIFY(text.contains("\"mia_samples\": \"auto\""));
    // Keys in the order of FORMATS.md, not alphabetical.
    QVERIFY(text.indexOf("\"transmitters\"") < text.indexOf("\"receivers\""));
    QVERIFY(text.indexOf("\"receivers\"") < text.indexOf("\"targets\""));
    QVERIFY(text.indexOf("\"step_s\"") < text.indexOf("\"duration_s\""));
    // Other tools read it too.
    QJsonParseError error;
    QJsonDocument::fromJson(text.toUtf8(), &error);
    QCOMPARE(error.error, QJsonParseError::NoError);
}

void TestScenarioIo::saveAndLoadFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const ScenarioLoadResult r = parseScenario(kExample, kSource, policyNames());
    QVERIFY(r.ok());
    const std::string path = dir.filePath("saved.msts.json").toStdString();
    std::string error;
    QVERIFY2(saveScenarioFile(*r.scenario, path, &error), error.c_str());
    QVERIFY(error.empty());
    const ScenarioLoadResult back = loadScenarioFile(path, policyNames());
    QVERIFY2(back.ok(), qPrintable(allMessages(back)));
    QCOMPARE(scenarioToJson(*back.scenario), scenarioToJson(*r.scenario));
    // Saving again over the file replaces it.
    Scenario changed = *back.scenario;
    changed.policy.standoffM = 1234.5;
    QVERIFY(saveScenarioFile(changed, path, &error));
    QCOMPARE(loadScenarioFile(path, policyNames()).scenario->policy.standoffM, 1234.5);
}

void TestScenarioIo::saveToUnwritablePath()
{
    const ScenarioLoadResult r = parseScenario(kExample, kSource, policyNames());
    QVERIFY(r.ok());
    const std::string path = "/nonexistent-dir-msts/x.msts.json";
    std::string error;
    QVERIFY(!saveScenarioFile(*r.scenario, path, &error));
    QVERIFY2(QString::fromStdString(error).startsWith(QString::fromStdString(path) + ": "), error.c_str());
    QVERIFY(!saveScenarioFile(*r.scenario, path, nullptr));
}

void TestScenarioIo::loadUnreadableFile()
{
    const std::string missing = "/nonexistent-dir-msts/missing.msts.json";
    ScenarioLoadResult r = loadScenarioFile(missing, policyNames());
    QVERIFY(!r.ok());
    QVERIFY(!r.scenario);
    QCOMPARE(r.errors.size(), std::size_t(1));
    QVERIFY2(r.errors[0].message.starts_with(missing + ": cannot read"), r.errors[0].message.c_str());

    QTemporaryDir dir;
    r = loadScenarioFile(dir.path().toStdString(), policyNames());
    QVERIFY(!r.ok());
    QVERIFY2(r.errors[0].message.starts_with(dir.path().toStdString() + ": cannot read"), r.errors[0].message.c_str());
}

void TestScenarioIo::validEdits_data()
{
    QTest::addColumn<QStringList>("edits");
    QTest::newRow("fixed receiver at rest") << QStringList{"receivers[1].mobile=false", "receivers[1].speed_mps=0"};
    QTest::newRow("smallest double") << QStringList{"measurement.floor_delay_s=5e-324"};
    QTest::newRow("seed 0") << QStringList{"seed=0"};
    QTest::newRow("seed 2^53 - 1") << QStringList{"seed=9007199254740991"};
    QTest::newRow("integral seed as 1.0") << QStringList{"seed=1.0"};
    QTest::newRow("step 60") << QStringList{"time.step_s=60", "time.duration_s=120"};
    QTest::newRow("1e6 steps") << QStringList{"time.step_s=0.5", "time.duration_s=500000"};
    QTest::newRow("step 0.1") << QStringList{"time.step_s=0.1", "time.duration_s=1500"};
    QTest::newRow("position at 1e7") << QStringList{"targets[0].position_m=[-10000000, 10000000]"};
    QTest::newRow("carrier bounds") << QStringList{"transmitters[0].carrier_hz=1e6"};
    QTest::newRow("alpha ipp exactly 10") << QStringList{"transmitters[0].pulse_alpha_per_s=10",
                                                          "transmitters[0].ipp_s=1"};
    QTest::newRow("grid 721, 2 mobile") << QStringList{"policy.grid_points=721", "policy.solver=\"grid\""};
    QTest::newRow("grid 56^4 <= 1e7") << QStringList{"receivers=" + receiversText(4), "policy.solver=\"grid\"",
                                                     "policy.grid_points=56"};
    QTest::newRow("auto 721, 5 mobile") << QStringList{"receivers=" + receiversText(5), "policy.grid_points=721"};
    QTest::newRow("grid, 5 receivers, 3 fixed")
        << QStringList{"receivers=" + receiversText(5), "policy.solver=\"grid\"", "receivers[0].mobile=false",
                       "receivers[1].mobile=false", "receivers[2].mobile=false"};
    QTest::newRow("mia_samples 4M+1") << QStringList{"policy.mia_samples=5"};
    QTest::newRow("mia_samples 1000") << QStringList{"policy.mia_samples=1000"};
    QTest::newRow("tdoa") << QStringList{"measurement.kind=\"tdoa\""};
    QTest::newRow("perturbed") << QStringList{"filter.initial_estimate=\"perturbed\""};
    QTest::newRow("target estimate") << QStringList{"targets[0].initial_estimate=[0, 50000, 8, 99]"};
    QTest::newRow("ecm one weight") << QStringList{"policy.ecm_weights=[0, 0, 0, 1]"};
    QTest::newRow("every policy")
        << QStringList{"policy.name=\"random\""};
    QTest::newRow("16 transmitters")
        << QStringList{"transmitters=" + arrayOf(16, [](int i) {
                           return QStringLiteral(R"({"name": "T%1", "position_m": [0, %2]})").arg(i).arg(i);
                       }),
                       "policy.mia_samples=65"};
    QTest::newRow("64 receivers") << QStringList{"receivers=" + receiversText(64)};
    QTest::newRow("no name") << QStringList{"-name", "-description"};
}

void TestScenarioIo::validEdits()
{
    QFETCH(QStringList, edits);
    const ScenarioLoadResult r = parseScenario(editedDocument(kExample, edits), kSource, policyNames());
    QVERIFY2(r.ok(), qPrintable(allMessages(r)));
    QVERIFY(r.errors.empty());
}

void TestScenarioIo::overrides_data()
{
    QTest::addColumn<QStringList>("sets");
    QTest::addColumn<QString>("path");  // in the resolved scenario
    QTest::addColumn<QString>("value"); // JSON
    QTest::newRow("standoff") << QStringList{"policy.standoff_m=2000"} << "policy.standoff_m" << "2000";
    QTest::newRow("bracket index") << QStringList{"receivers[1].speed_mps=50"} << "receivers[1].speed_mps" << "50";
    QTest::newRow("dotted index") << QStringList{"receivers.1.speed_mps=60"} << "receivers[1].speed_mps" << "60";
    QTest::newRow("boolean") << QStringList{"receivers[0].mobile=false"} << "receivers[0].mobile" << "false";
    QTest::newRow("plain string") << QStringList{"policy.name=mii"} << "policy.name" << "\"mii\"";
    QTest::newRow("quoted string") << QStringList{"policy.name=\"ecm\""} << "policy.name" << "\"ecm\"";
    QTest::newRow("string with spaces") << QStringList{"description=two words"} << "description"
                                        << "\"two words\"";
    QTest::newRow("empty string") << QStringList{"description="} << "description" << "\"\"";
    QTest::newRow("array") << QStringList{"transmitters[0].position_m=[5, -5]"} << "transmitters[0].position_m"
                           << "[5, -5]";
    QTest::newRow("object") << QStringList{"time={\"step_s\": 0.5, \"duration_s\": 10}"} << "time.step_s" << "0.5";
    QTest::newRow("later wins") << QStringList{"policy.grid_points=11", "policy.grid_points=21"}
                                << "policy.grid_points" << "21";
    QTest::newRow("estimate") << QStringList{"targets[0].initial_estimate=[1, 2, 3, 4]"}
                              << "targets[0].initial_estimate" << "[1, 2, 3, 4]";
    QTest::newRow("mia samples") << QStringList{"policy.mia_samples=12"} << "policy.mia_samples" << "12";
    QTest::newRow("seed") << QStringList{"seed=42"} << "seed" << "42";
}

void TestScenarioIo::overrides()
{
    QFETCH(QStringList, sets);
    QFETCH(QString, path);
    QFETCH(QString, value);
    std::vector<std::string> overrides;
    for (const QString &s : sets)
        overrides.push_back(s.toStdString());
    const ScenarioLoadResult r = parseScenario(kExample, kSource, policyNames(), overrides);
    QVERIFY2(r.ok(), qPrintable(allMessages(r)));
    QCOMPARE(valueAt(scenarioToJson(*r.scenario), path), jsonValue(value));
    // Without the override the value is the file's.
    const ScenarioLoadResult plain = parseScenario(kExample, kSource, policyNames());
    QVERIFY(valueAt(scenarioToJson(*plain.scenario), path) != jsonValue(value));
}

void TestScenarioIo::overrideCreatesSection()
{
    const ScenarioLoadResult r =
        parseScenario(kMinimal, kSource, policyNames(), {"policy.standoff_m=2000", "policy.name=ecm"});
    QVERIFY2(r.ok(), qPrintable(allMessages(r)));
    QCOMPARE(r.scenario->policy.standoffM, 2000.0);
    QCOMPARE(r.scenario->policy.name, std::string("ecm"));
    QCOMPARE(r.scenario->policy.gridPoints, 41); // the rest of the section keeps its defaults
}

void TestScenarioIo::badOverrides_data()
{
    QTest::addColumn<QString>("set");
    QTest::addColumn<QString>("message"); // the expected start of the message
    QTest::newRow("range") << "receivers[1].speed_mps=-3"
                           << "--set receivers[1].speed_mps=-3: receivers[1].speed_mps: must be in (0, 1000] (got -3)";
    QTest::newRow("range, dotted") << "receivers.1.speed_mps=-3"
                                   << "--set receivers.1.speed_mps=-3: receivers[1].speed_mps: must be in (0, 1000] (got -3)";
    QTest::newRow("unknown key") << "policy.standof_m=2000"
                                 << R"(--set policy.standof_m=2000: policy.standof_m: unknown key (did you mean "standoff_m"?))";
    QTest::newRow("unknown section") << "polcy.standoff_m=1" << "--set polcy.standoff_m=1: polcy: unknown key";
    QTest::newRow("no such element") << "receivers[5].speed_mps=1"
                                     << "--set receivers[5].speed_mps=1: receivers[5] does not exist (receivers has 2 elements)";
    QTest::newRow("no such element, dotted") << "targets.1.speed_mps=1"
                                             << "--set targets.1.speed_mps=1: targets[1] does not exist";
    QTest::newRow("no equals") << "policy.standoff_m" << "--set policy.standoff_m: expected KEY=VALUE";
    QTest::newRow("empty key") << "=5" << "--set =5: empty key";
    QTest::newRow("empty segment") << "policy..name=mii" << "--set policy..name=mii: empty segment";
    QTest::newRow("bad index") << "receivers[x].speed_mps=1" << "--set receivers[x].speed_mps=1: malformed index";
    QTest::newRow("into a scalar") << "policy.name.x=1" << R"(--set policy.name.x=1: policy.name is "mia", not an object)";
    QTest::newRow("key into an array") << "receivers.speed_mps=1"
                                       << "--set receivers.speed_mps=1: receivers is an array; name an element";
    QTest::newRow("overflow") << "policy.grid_points=1e999" << "--set policy.grid_points=1e999: number out of range";
    QTest::newRow("integer") << "policy.grid_points=41.5"
                             << "--set policy.grid_points=41.5: policy.grid_points: must be an integer in [2, 721] (got 41.5)";
    QTest::newRow("plain string policy") << "policy.name=foo"
                                         << R"(--set policy.name=foo: policy.name: unknown policy "foo")";
    QTest::newRow("not a number") << "time.step_s=fast" << R"(--set time.step_s=fast: time.step_s: must be a number (got "fast"))";
    QTest::newRow("dependent rule") << "transmitters[0].ipp_s=0.00001"
                                    << "--set transmitters[0].ipp_s=0.00001: transmitters[0].pulse_alpha_per_s: "
                                       "pulse_alpha_per_s * ipp_s must be >= 10";
    QTest::newRow("whole object") << "policy={\"horizon_steps\": 60}"
                                  << "--set policy={\"horizon_steps\": 60}: policy.horizon_steps: must be an integer "
                                     "in [1, 50] (got 60)";
}

void TestScenarioIo::badOverrides()
{
    QFETCH(QString, set);
    QFETCH(QString, message);
    const ScenarioLoadResult r = parseScenario(kExample, kSource, policyNames(), {set.toStdString()});
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(1));
    QVERIFY2(QString::fromStdString(r.errors[0].message).startsWith(message), r.errors[0].message.c_str());
}

void TestScenarioIo::fileAndOverrideErrorsTogether()
{
    const QByteArray doc = editedDocument(kExample, {"targets[0].weight=0"});
    const ScenarioLoadResult r = parseScenario(doc, kSource, policyNames(), {"policy.standoff_m=-1", "bad", "seed=7"});
    QCOMPARE(r.errors.size(), std::size_t(3));
    QVERIFY2(QString::fromStdString(r.errors[0].message)
                 .contains(QRegularExpression("^test\\.msts\\.json:\\d+: targets\\[0\\]\\.weight: must be > 0")),
             qPrintable(allMessages(r)));
    QVERIFY(hasError(r, "--set bad: expected KEY=VALUE"));
    QVERIFY(hasError(r, "--set policy.standoff_m=-1: policy.standoff_m: must be >= 0 (got -1)"));

    // An override fixes an error of the file.
    const ScenarioLoadResult fixed = parseScenario(doc, kSource, policyNames(), {"targets[0].weight=2"});
    QVERIFY2(fixed.ok(), qPrintable(allMessages(fixed)));
    QCOMPARE(fixed.scenario->targets[0].weight, 2.0);

    // A syntax error in the file stops everything before the overrides.
    const ScenarioLoadResult broken = parseScenario("{ \"version\": 1,, }", kSource, policyNames(), {"seed=1"});
    QCOMPARE(broken.errors.size(), std::size_t(1));
    QVERIFY(broken.errors[0].message.starts_with("test.msts.json:1:"));
}

void TestScenarioIo::knownPolicies()
{
    const auto &names = policyNames();
    for (const char *name : {"ecm", "mii", "mia", "random", "fixed"}) {
        QVERIFY(std::find(names.begin(), names.end(), name) != names.end());
        const ScenarioLoadResult r =
            parseScenario(kExample, kSource, policyNames(), {std::string("policy.name=") + name});
        QVERIFY2(r.ok(), qPrintable(allMessages(r)));
        QCOMPARE(r.scenario->policy.name, std::string(name));
    }
}

QTEST_GUILESS_MAIN(TestScenarioIo)
#include "tst_scenarioio.moc"
