// Scenario files (core/scenario/ScenarioIo): every file in scenarios/ loads, save/load round trips, every
// validation rule of FORMATS.md gives an error naming the file, the key path and the reason, and
// --set overrides work and are reported as --set.
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"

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
#include <atomic>
#include <csignal>
#include <functional>
#include <memory>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace msts;

namespace {

const char *const kSource = "test.msts.json";

// The example of FORMATS.md, verbatim: the base every malformed document is derived from.
const QByteArray kExample = R"({
  "format": "msts-scenario",
  "version": 1,
  "name": "paper-2010",
  "description": "Zhan, Casbeer, Swindlehurst 2010, Sec. IV-A",
  "seed": 1,
  "time": { "step_s": 1.0, "duration_s": 1500 },
  "environment": { "noise_temperature_k": 290 },
  "measurement": { "kind": "delay", "noise": true, "floor_delay_s": 0, "floor_doppler_hz": 0 },
  "transmitters": [
    { "name": "Base", "position_m": [0, 0], "velocity_mps": [0, 0],
      "avg_power_w": 15, "carrier_hz": 10e9, "gain_db": 40, "pulses": 31,
      "ipp_s": 0.001, "pulse_alpha_per_s": 1e5, "losses_db": 0 }
  ],
  "receivers": [
    { "name": "UAV 1", "position_m": [10000, 20000], "heading_deg": 0,
      "speed_mps": 113.13708498984761, "max_turn_deg_per_step": 20,
      "gain_db": 30, "noise_figure_db": 5, "mobile": true },
    { "name": "UAV 2", "position_m": [10000, 10000], "heading_deg": 0 }
  ],
  "targets": [
    { "name": "Target", "position_m": [0, 50000], "speed_mps": 100, "heading_deg": 85,
      "rcs_m2": 100, "process_noise": [50, 50, 3, 3], "weight": 1 }
  ],
  "filter": { "process_noise": [50, 50, 3, 3], "initial_covariance": [1, 1, 1, 1],
              "initial_estimate": "truth" },
  "policy": { "name": "mia", "ecm_weights": [1, 1, 1, 1], "solver": "auto",
              "grid_points": 41, "mia_samples": "auto", "standoff_m": 0, "horizon_steps": 1 },
  "metrics": { "divergence_m": 5000 }
}
)";

const QByteArray kMinimal = R"({
  "format": "msts-scenario",
  "version": 1,
  "transmitters": [ { "name": "Tx", "position_m": [0, 0] } ],
  "receivers": [ { "name": "Rx", "position_m": [1000, 0] } ],
  "targets": [ { "name": "T", "position_m": [0, 30000] } ]
}
)";

QString sourceDir() { return QStringLiteral(MSTS_SOURCE_DIR); }

QJsonObject exampleObject() { return QJsonDocument::fromJson(kExample).object(); }

// Splits "a.b[1].c" into its first segment and the rest ("a", "b[1].c"; "[1]", "c").
std::pair<QString, QString> splitPath(const QString &path)
{
    if (path.startsWith(u'[')) {
        const auto close = path.indexOf(u']');
        QString rest = path.mid(close + 1);
        if (rest.startsWith(u'.'))
            rest.remove(0, 1);
        return {path.left(close + 1), rest};
    }
    const auto end = path.indexOf(QRegularExpression(QStringLiteral("[.\\[]")));
    if (end < 0)
        return {path, QString()};
    QString rest = path.mid(end);
    if (rest.startsWith(u'.'))
        rest.remove(0, 1);
    return {path.left(end), rest};
}

// The document with the value at path set (or removed, for an undefined value).
QJsonValue edited(const QJsonValue &node, const QString &path, const QJsonValue &value)
{
    if (path.isEmpty())
        return value;
    const auto [head, rest] = splitPath(path);
    if (head.startsWith(u'[')) {
        const auto index = head.mid(1, head.size() - 2).toLongLong();
        QJsonArray a = node.toArray();
        if (rest.isEmpty() && value.isUndefined())
            a.removeAt(index);
        else if (index >= a.size())
            a.append(edited(QJsonValue(), rest, value));
        else
            a.replace(index, edited(a.at(index), rest, value));
        return a;
    }
    QJsonObject o = node.toObject();
    if (rest.isEmpty() && value.isUndefined())
        o.remove(head);
    else
        o.insert(head, edited(o.value(head), rest, value));
    return o;
}

QJsonValue valueAt(const QJsonValue &node, const QString &path)
{
    if (path.isEmpty())
        return node;
    const auto [head, rest] = splitPath(path);
    if (head.startsWith(u'['))
        return valueAt(node.toArray().at(head.mid(1, head.size() - 2).toLongLong()), rest);
    return valueAt(node.toObject().value(head), rest);
}

QJsonValue jsonValue(const QString &text)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(("[" + text + "]").toUtf8(), &error);
    if (error.error != QJsonParseError::NoError || doc.array().size() != 1)
        qFatal("test data: not a JSON value: %s", qPrintable(text));
    return doc.array().at(0);
}

// Edits: "path=JSON" sets, "-path" removes.
QByteArray editedDocument(const QByteArray &base, const QStringList &edits)
{
    QJsonValue doc = QJsonDocument::fromJson(base).object();
    for (const QString &edit : edits) {
        if (edit.startsWith(u'-')) {
            doc = edited(doc, edit.mid(1), QJsonValue(QJsonValue::Undefined));
        } else {
            const auto eq = edit.indexOf(u'=');
            doc = edited(doc, edit.left(eq), jsonValue(edit.mid(eq + 1)));
        }
    }
    return QJsonDocument(doc.toObject()).toJson();
}

QString allMessages(const ScenarioLoadResult &r)
{
    QStringList lines;
    for (const ScenarioError &e : r.errors)
        lines << QString::fromStdString(e.message);
    return lines.join(u'\n');
}

bool hasError(const ScenarioLoadResult &r, const QString &fragment)
{
    return std::any_of(r.errors.begin(), r.errors.end(),
                       [&](const ScenarioError &e) { return QString::fromStdString(e.message).contains(fragment); });
}

// A JSON array of n objects made by element(i).
QString arrayOf(int n, const std::function<QString(int)> &element)
{
    QStringList items;
    for (int i = 0; i < n; ++i)
        items << element(i);
    return "[" + items.join(u',') + "]";
}

QString receiversText(int n)
{
    return arrayOf(n, [](int i) {
        return QStringLiteral(R"({"name": "R%1", "position_m": [%2, 0]})").arg(i).arg(1000 * i);
    });
}

// The 1-based line of the first occurrence of text in doc.
int lineOf(const QByteArray &doc, const QByteArray &text)
{
    return static_cast<int>(doc.left(doc.indexOf(text)).count('\n')) + 1;
}

} // namespace

class TestScenarioIo : public QObject {
    Q_OBJECT

private slots:
    void scenarioFilesLoad_data();
    void scenarioFilesLoad();
    void paperScenarioMatchesModel();
    void standoffScenarioDiffersOnlyInStandoff();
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
    void validationRules_data();
    void validationRules();
    void missingRequiredKey_data();
    void missingRequiredKey();
    void syntaxErrors_data();
    void syntaxErrors();
    void numberOverflow_data();
    void numberOverflow();
    void duplicateKey();
    void booleanIsNotANumber();
    void errorsAreCollected();
    void semanticErrorHasLine();
    void overrides_data();
    void overrides();
    void overrideCreatesSection();
    void badOverrides_data();
    void badOverrides();
    void fileAndOverrideErrorsTogether();
    void validateScenarioInCode();
    void knownPolicies();
    void streamLargerThanTheLimit_data();
    void streamLargerThanTheLimit();
    void loadsFromAFifo();
    void longKeyIsShortenedInMessages_data();
    void longKeyIsShortenedInMessages();
    void largeContainers_data();
    void largeContainers();
    void manyErrorsAreCounted();
    void valuesOfUnknownKeysAreNotKept();
    void tooManyValues();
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

void TestScenarioIo::validationRules_data()
{
    QTest::addColumn<QStringList>("edits");
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("reason");
    const auto row = [](const char *name, QStringList edits, QString path, QString reason) {
        QTest::newRow(name) << edits << path << reason;
    };

    // format, version
    row("format wrong", {"format=\"msts\""}, "format", R"(must be "msts-scenario" (got "msts"))");
    row("format number", {"format=1"}, "format", R"(must be "msts-scenario" (got 1))");
    row("version 2", {"version=2"}, "version", "unsupported version 2; this program reads version 1");
    row("version 1.5", {"version=1.5"}, "version", "must be the integer 1 (got 1.5)");
    row("version string", {"version=\"1\""}, "version", R"(must be the integer 1 (got "1"))");
    // seed
    row("seed negative", {"seed=-1"}, "seed", "must be an integer in [0, 2^53) (got -1)");
    row("seed fractional", {"seed=1.5"}, "seed", "must be an integer in [0, 2^53) (got 1.5)");
    row("seed 2^53", {"seed=9007199254740992"}, "seed", "must be an integer in [0, 2^53)");
    row("seed string", {"seed=\"1\""}, "seed", R"(must be a number (got "1"))");
    // time
    row("step 0", {"time.step_s=0"}, "time.step_s", "must be in (0, 60] (got 0)");
    row("step 61", {"time.step_s=61"}, "time.step_s", "must be in (0, 60] (got 61)");
    row("duration 0", {"time.duration_s=0"}, "time.duration_s", "must be > 0 (got 0)");
    row("duration negative", {"time.duration_s=-5"}, "time.duration_s", "must be > 0 (got -5)");
    row("duration not whole", {"time.duration_s=10.5"}, "time.duration_s", "must be a whole number of steps");
    row("step not dividing", {"time.step_s=0.7", "time.duration_s=10"}, "time.duration_s",
        "must be a whole number of steps: duration_s / step_s = 10 / 0.7");
    row("too many steps", {"time.duration_s=2000000"}, "time.duration_s", "must be at most 1e6 steps (got");
    row("time not object", {"time=5"}, "time", "must be an object (got 5)");
    row("time unknown key", {"time.steps=5"}, "time.steps", "unknown key");
    // environment
    row("temperature 0", {"environment.noise_temperature_k=0"}, "environment.noise_temperature_k",
        "must be in (0, 10000] (got 0)");
    row("temperature high", {"environment.noise_temperature_k=20000"}, "environment.noise_temperature_k",
        "must be in (0, 10000] (got 20000)");
    // measurement
    row("kind", {"measurement.kind=\"range\""}, "measurement.kind",
        R"(must be one of "delay", "tdoa" (got "range"))");
    row("noise string", {"measurement.noise=\"yes\""}, "measurement.noise", R"(must be true or false (got "yes"))");
    row("noise number", {"measurement.noise=1"}, "measurement.noise", "must be true or false (got 1)");
    row("floor delay", {"measurement.floor_delay_s=-1e-9"}, "measurement.floor_delay_s", "must be >= 0 (got -1e-9)");
    row("floor doppler", {"measurement.floor_doppler_hz=-1"}, "measurement.floor_doppler_hz", "must be >= 0 (got -1)");
    // counts
    row("no transmitters", {"transmitters=[]"}, "transmitters", "must list 1 to 16 transmitters (got 0)");
    row("17 transmitters", {"transmitters=" + arrayOf(17, [](int i) {
            return QStringLiteral(R"({"name": "T%1", "position_m": [0, %1]})").arg(i);
        })}, "transmitters", "must list 1 to 16 transmitters (got 17)");
    row("no receivers", {"receivers=[]"}, "receivers", "must list 1 to 64 receivers (got 0)");
    row("65 receivers", {"receivers=" + receiversText(65)}, "receivers", "must list 1 to 64 receivers (got 65)");
    row("no targets", {"targets=[]"}, "targets", "must list 1 to 32 targets (got 0)");
    row("33 targets", {"targets=" + arrayOf(33, [](int i) {
            return QStringLiteral(R"({"name": "G%1", "position_m": [%1, 40000]})").arg(i);
        })}, "targets", "must list 1 to 32 targets (got 33)");
    row("transmitters not array", {"transmitters={}"}, "transmitters", "must be an array of transmitter objects");
    row("receiver not object", {"receivers[1]=5"}, "receivers[1]", "must be a receiver object (got 5)");
    // arrays and positions
    row("position 3 numbers", {"transmitters[0].position_m=[1, 2, 3]"}, "transmitters[0].position_m",
        "must be an array of 2 numbers (got [1, 2, 3])");
    row("position string", {"transmitters[0].position_m=\"0,0\""}, "transmitters[0].position_m",
        R"(must be an array of 2 numbers (got "0,0"))");
    row("position element string", {"receivers[0].position_m=[\"a\", 0]"}, "receivers[0].position_m[0]",
        R"(must be a number (got "a"))");
    row("position too far", {"targets[0].position_m=[20000000, 0]"}, "targets[0].position_m[0]",
        "must be in [-1e7, 1e7] (got 2e7)");
    row("position too far negative", {"receivers[1].position_m=[0, -10000001]"}, "receivers[1].position_m[1]",
        "must be in [-1e7, 1e7] (got -10000001)");
    row("velocity 1 number", {"transmitters[0].velocity_mps=[1]"}, "transmitters[0].velocity_mps",
        "must be an array of 2 numbers (got [1])");
    row("velocity boolean", {"transmitters[0].velocity_mps=[1, true]"}, "transmitters[0].velocity_mps[1]",
        "must be a number (got true)");
    // transmitter
    row("power 0", {"transmitters[0].avg_power_w=0"}, "transmitters[0].avg_power_w", "must be in (0, 1e9] (got 0)");
    row("power high", {"transmitters[0].avg_power_w=2e9"}, "transmitters[0].avg_power_w",
        "must be in (0, 1e9] (got 2e9)");
    row("carrier low", {"transmitters[0].carrier_hz=1e5"}, "transmitters[0].carrier_hz",
        "must be in [1e6, 1e12] (got 1e5)");
    row("carrier high", {"transmitters[0].carrier_hz=2e12"}, "transmitters[0].carrier_hz",
        "must be in [1e6, 1e12] (got 2e12)");
    row("tx gain high", {"transmitters[0].gain_db=81"}, "transmitters[0].gain_db", "must be in [-50, 80] (got 81)");
    row("tx gain low", {"transmitters[0].gain_db=-51"}, "transmitters[0].gain_db", "must be in [-50, 80] (got -51)");
    row("pulses fractional", {"transmitters[0].pulses=31.5"}, "transmitters[0].pulses",
        "must be an integer in [1, 1e6] (got 31.5)");
    row("pulses 0", {"transmitters[0].pulses=0"}, "transmitters[0].pulses", "must be an integer in [1, 1e6] (got 0)");
    row("pulses high", {"transmitters[0].pulses=2000000"}, "transmitters[0].pulses",
        "must be an integer in [1, 1e6] (got 2e6)");
    row("ipp 0", {"transmitters[0].ipp_s=0"}, "transmitters[0].ipp_s", "must be in (0, 1] (got 0)");
    row("ipp high", {"transmitters[0].ipp_s=1.5"}, "transmitters[0].ipp_s", "must be in (0, 1] (got 1.5)");
    row("alpha 0", {"transmitters[0].pulse_alpha_per_s=0"}, "transmitters[0].pulse_alpha_per_s",
        "must be > 0 (got 0)");
    row("alpha ipp < 10", {"transmitters[0].pulse_alpha_per_s=1000"}, "transmitters[0].pulse_alpha_per_s",
        "pulse_alpha_per_s * ipp_s must be >= 10 (got 1000 * 0.001 = 1)");
    row("losses negative", {"transmitters[0].losses_db=-1"}, "transmitters[0].losses_db",
        "must be in [0, 100] (got -1)");
    row("losses high", {"transmitters[0].losses_db=101"}, "transmitters[0].losses_db",
        "must be in [0, 100] (got 101)");
    // receiver
    row("speed negative", {"receivers[1].speed_mps=-3"}, "receivers[1].speed_mps", "must be in (0, 1000] (got -3)");
    row("speed 0 mobile", {"receivers[0].speed_mps=0"}, "receivers[0].speed_mps", "must be in (0, 1000] (got 0)");
    row("speed high", {"receivers[0].speed_mps=1001"}, "receivers[0].speed_mps", "must be in (0, 1000] (got 1001)");
    row("speed negative fixed", {"receivers[0].mobile=false", "receivers[0].speed_mps=-1"}, "receivers[0].speed_mps",
        "must be >= 0 (got -1)");
    row("turn 0", {"receivers[0].max_turn_deg_per_step=0"}, "receivers[0].max_turn_deg_per_step",
        "must be in (0, 180] (got 0)");
    row("turn high", {"receivers[0].max_turn_deg_per_step=181"}, "receivers[0].max_turn_deg_per_step",
        "must be in (0, 180] (got 181)");
    row("rx gain high", {"receivers[0].gain_db=90"}, "receivers[0].gain_db", "must be in [-50, 80] (got 90)");
    row("noise figure negative", {"receivers[0].noise_figure_db=-1"}, "receivers[0].noise_figure_db",
        "must be in [0, 50] (got -1)");
    row("noise figure high", {"receivers[0].noise_figure_db=51"}, "receivers[0].noise_figure_db",
        "must be in [0, 50] (got 51)");
    row("mobile string", {"receivers[0].mobile=\"true\""}, "receivers[0].mobile",
        R"(must be true or false (got "true"))");
    row("heading string", {"receivers[1].heading_deg=\"north\""}, "receivers[1].heading_deg",
        R"(must be a number (got "north"))");
    row("null", {"receivers[0].gain_db=null"}, "receivers[0].gain_db", "must be a number (got null)");
    // target
    row("target speed negative", {"targets[0].speed_mps=-1"}, "targets[0].speed_mps",
        "must be in [0, 10000] (got -1)");
    row("target speed high", {"targets[0].speed_mps=20000"}, "targets[0].speed_mps",
        "must be in [0, 10000] (got 20000)");
    row("rcs 0", {"targets[0].rcs_m2=0"}, "targets[0].rcs_m2", "must be in (0, 1e6] (got 0)");
    row("rcs high", {"targets[0].rcs_m2=2e6"}, "targets[0].rcs_m2", "must be in (0, 1e6] (got 2e6)");
    row("target q 3 numbers", {"targets[0].process_noise=[1, 1, 1]"}, "targets[0].process_noise",
        "must be an array of 4 numbers (got [1, 1, 1])");
    row("target q negative", {"targets[0].process_noise=[50, 50, -3, 3]"}, "targets[0].process_noise[2]",
        "must be >= 0 (got -3)");
    row("weight 0", {"targets[0].weight=0"}, "targets[0].weight", "must be > 0 (got 0)");
    row("weight negative", {"targets[0].weight=-1"}, "targets[0].weight", "must be > 0 (got -1)");
    row("target estimate word", {"targets[0].initial_estimate=\"exact\""}, "targets[0].initial_estimate",
        R"(must be "truth", "perturbed" or an array [x, y, vx, vy] (got "exact"))");
    row("target estimate 3", {"targets[0].initial_estimate=[1, 2, 3]"}, "targets[0].initial_estimate",
        "must be an array of 4 numbers [x, y, vx, vy] (got [1, 2, 3])");
    row("target estimate far", {"targets[0].initial_estimate=[2e7, 0, 0, 0]"}, "targets[0].initial_estimate[0]",
        "must be in [-1e7, 1e7] (got 2e7)");
    // filter
    row("filter q negative", {"filter.process_noise=[1, 1, 1, -1]"}, "filter.process_noise[3]",
        "must be >= 0 (got -1)");
    row("filter p0 zero", {"filter.initial_covariance=[1, 0, 1, 1]"}, "filter.initial_covariance[1]",
        "must be > 0 (got 0)");
    row("filter p0 2 numbers", {"filter.initial_covariance=[1, 1]"}, "filter.initial_covariance",
        "must be an array of 4 numbers");
    row("filter estimate word", {"filter.initial_estimate=\"foo\""}, "filter.initial_estimate",
        R"(must be "truth", "perturbed" or an array [x, y, vx, vy] (got "foo"))");
    row("filter estimate element", {"filter.initial_estimate=[0, 0, 0, \"a\"]"}, "filter.initial_estimate[3]",
        R"(must be a number (got "a"))");
    // policy
    row("policy unknown", {"policy.name=\"foo\""}, "policy.name",
        R"(unknown policy "foo" (known: ecm, mii, mia, random, fixed))");
    row("policy number", {"policy.name=3"}, "policy.name", "unknown policy 3");
    row("solver", {"policy.solver=\"newton\""}, "policy.solver",
        R"(must be one of "grid", "quasi-newton", "auto" (got "newton"))");
    row("grid 1", {"policy.grid_points=1"}, "policy.grid_points", "must be an integer in [2, 721] (got 1)");
    row("grid 722", {"policy.grid_points=722"}, "policy.grid_points", "must be an integer in [2, 721] (got 722)");
    row("grid fractional", {"policy.grid_points=41.5"}, "policy.grid_points",
        "must be an integer in [2, 721] (got 41.5)");
    row("grid 41^5", {"receivers=" + receiversText(5), "policy.solver=\"grid\""}, "policy.grid_points",
        R"(41^5 = 115856201 headings, more than 1e7; use "solver": "quasi-newton")");
    row("grid 57^4", {"receivers=" + receiversText(4), "policy.solver=\"grid\"", "policy.grid_points=57"},
        "policy.grid_points", "quasi-newton");
    row("mia samples low", {"policy.mia_samples=4"}, "policy.mia_samples",
        R"(must be "auto" or an integer in [5, 1000])");
    row("mia samples low, 2 tx", {"transmitters[1]={\"name\": \"Tx2\", \"position_m\": [5, 5]}",
                                  "policy.mia_samples=8"},
        "policy.mia_samples", "integer in [9, 1000] (got 8); at least 4M + 1 = 9 for M = 2 transmitters");
    row("mia samples high", {"policy.mia_samples=1001"}, "policy.mia_samples", "(got 1001)");
    row("mia samples word", {"policy.mia_samples=\"many\""}, "policy.mia_samples", R"((got "many"))");
    row("mia samples fractional", {"policy.mia_samples=5.5"}, "policy.mia_samples", "(got 5.5)");
    row("mia samples boolean", {"policy.mia_samples=true"}, "policy.mia_samples", "(got true)");
    row("standoff negative", {"policy.standoff_m=-1"}, "policy.standoff_m", "must be >= 0 (got -1)");
    row("horizon 0", {"policy.horizon_steps=0"}, "policy.horizon_steps", "must be an integer >= 1 (got 0)");
    row("horizon fractional", {"policy.horizon_steps=1.5"}, "policy.horizon_steps",
        "must be an integer >= 1 (got 1.5)");
    row("horizon 2", {"policy.horizon_steps=2"}, "policy.horizon_steps",
        "receding horizon is not implemented yet; must be 1 (got 2)");
    row("ecm all zero", {"policy.ecm_weights=[0, 0, 0, 0]"}, "policy.ecm_weights", "must not be all zero");
    row("ecm 3 numbers", {"policy.ecm_weights=[1, 1, 1]"}, "policy.ecm_weights", "must be an array of 4 numbers");
    row("ecm negative", {"policy.ecm_weights=[1, -1, 1, 1]"}, "policy.ecm_weights[1]", "must be >= 0 (got -1)");
    row("policy not object", {"policy=[]"}, "policy", "must be an object (got [])");
    // metrics
    row("divergence 0", {"metrics.divergence_m=0"}, "metrics.divergence_m", "must be > 0 (got 0)");
    row("divergence negative", {"metrics.divergence_m=-5"}, "metrics.divergence_m", "must be > 0 (got -5)");
    // names
    row("name empty", {"transmitters[0].name=\"\""}, "transmitters[0].name", "must not be empty");
    row("name number", {"receivers[0].name=5"}, "receivers[0].name", "must be a non-empty string (got 5)");
    row("name duplicate across lists", {"receivers[0].name=\"Base\""}, "receivers[0].name",
        R"(duplicate name "Base" (also transmitters[0].name))");
    row("name duplicate target", {"targets[0].name=\"UAV 2\""}, "targets[0].name",
        R"(duplicate name "UAV 2" (also receivers[1].name))");
    row("name duplicate within", {"receivers[1].name=\"UAV 1\""}, "receivers[1].name",
        R"(duplicate name "UAV 1" (also receivers[0].name))");
    row("scenario name number", {"name=5"}, "name", "must be a string (got 5)");
    row("description array", {"description=[]"}, "description", "must be a string (got [])");
    // unknown keys
    row("unknown top", {"colour=1"}, "colour", "unknown key");
    row("unknown receiver key", {"receivers[0].speed=100"}, "receivers[0].speed",
        R"(unknown key (did you mean "speed_mps"?))");
    row("unknown policy key", {"policy.standof_m=2000"}, "policy.standof_m",
        R"(unknown key (did you mean "standoff_m"?))");
    row("unknown target key", {"targets[0].initial_covariance=[1, 1, 1, 1]"}, "targets[0].initial_covariance",
        "unknown key");
    row("unknown key, swapped letters", {"measurement.nosie=true"}, "measurement.nosie",
        R"(unknown key (did you mean "noise"?))");
    row("unknown metrics key", {"metrics.rmse=1"}, "metrics.rmse", "unknown key (known here: divergence_m)");
}

void TestScenarioIo::validationRules()
{
    QFETCH(QStringList, edits);
    QFETCH(QString, path);
    QFETCH(QString, reason);
    const ScenarioLoadResult r = parseScenario(editedDocument(kExample, edits), kSource, policyNames());
    QVERIFY(!r.ok());
    QVERIFY(!r.scenario);
    QVERIFY(!r.errors.empty());
    const auto match = std::find_if(r.errors.begin(), r.errors.end(), [&](const ScenarioError &e) {
        const QString m = QString::fromStdString(e.message);
        return m.contains(": " + path + ": ") && m.contains(reason);
    });
    QVERIFY2(match != r.errors.end(), qPrintable("expected \"" + path + ": ..." + reason + "\", got:\n" + allMessages(r)));
    QCOMPARE(QString::fromStdString(match->keyPath), path);
    // Every message names the file (and here, the line: the document is indented).
    for (const ScenarioError &e : r.errors)
        QVERIFY2(QString::fromStdString(e.message).contains(QRegularExpression("^test\\.msts\\.json:\\d+: ")),
                 e.message.c_str());
}

void TestScenarioIo::missingRequiredKey_data()
{
    QTest::addColumn<QString>("path");
    for (const char *path : {"format", "version", "transmitters", "receivers", "targets", "transmitters[0].name",
                             "transmitters[0].position_m", "receivers[0].name", "receivers[1].position_m",
                             "targets[0].name", "targets[0].position_m"})
        QTest::newRow(path) << QString::fromLatin1(path);
}

void TestScenarioIo::missingRequiredKey()
{
    QFETCH(QString, path);
    const ScenarioLoadResult r = parseScenario(editedDocument(kExample, {"-" + path}), kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(1));
    const QString m = QString::fromStdString(r.errors[0].message);
    QVERIFY2(m.contains(QRegularExpression("^test\\.msts\\.json:\\d+: " + QRegularExpression::escape(path) +
                                           ": required key is missing")),
             qPrintable(m));
}

void TestScenarioIo::syntaxErrors_data()
{
    QTest::addColumn<QByteArray>("document");
    QTest::addColumn<QString>("position"); // LINE:COL
    QTest::addColumn<QString>("reason");
    QTest::newRow("missing comma") << QByteArray("{\n  \"format\": \"msts-scenario\"\n  \"version\": 1\n}")
                                   << "2:28" << R"(expected ',' or '}' after the value of "format")";
    QTest::newRow("trailing comma") << QByteArray("{\n  \"format\": \"msts-scenario\",\n  \"seed\": [1, 2,],\n}")
                                    << "3:16" << "trailing comma before ']'";
    QTest::newRow("trailing comma in object") << QByteArray("{\n  \"version\": 1,\n}") << "2:15"
                                              << "trailing comma before '}'";
    QTest::newRow("unterminated string") << QByteArray("{\n  \"version\": 1,\n  \"name\": \"paper\n}") << "3:11"
                                         << "unterminated string";
    QTest::newRow("unclosed object") << QByteArray("{\n  \"version\": 1,\n  \"time\": {\n") << "3:12"
                                     << "unexpected end of the document";
    QTest::newRow("text after the end") << QByteArray("{ \"version\": 1 }\n}\n") << "2:1" << "after the end";
    QTest::newRow("empty") << QByteArray("\n") << "1:1" << "the document is empty";
    QTest::newRow("leading dot") << QByteArray("{\n  \"seed\": .5\n}") << "2:11" << "write 0.5, not .5";
    QTest::newRow("leading zero") << QByteArray("{\n\n  \"seed\": 01\n}") << "3:11" << "leading zeros";
    QTest::newRow("dangling point") << QByteArray("{ \"seed\": 1. }") << "1:11" << "a digit must follow";
    QTest::newRow("NaN") << QByteArray("{\n  \"seed\": NaN\n}") << "2:11" << "'NaN' is not a JSON number";
    QTest::newRow("unquoted word") << QByteArray("{\n  \"policy\": { \"name\": mia }\n}") << "2:23"
                                   << "unexpected word 'mia' (strings need double quotes";
    QTest::newRow("unquoted key") << QByteArray("{\n  version: 1\n}") << "2:3" << "expected a key in double quotes";
    QTest::newRow("missing colon") << QByteArray("{ \"version\" 1 }") << "1:13" << "expected ':' after the key";
    QTest::newRow("bad escape") << QByteArray("{ \"name\": \"a\\x\" }") << "1:13" << "invalid escape sequence";
    QTest::newRow("invalid utf-8") << QByteArray("{ \"name\": \"caf\xe9\" }") << "1:15" << "invalid UTF-8";
    QTest::newRow("column counts characters") << QByteArray("{ \"name\": \"\xc3\xa9\xc3\xa9\", x }") << "1:17"
                                              << "expected a key in double quotes";
    QTest::newRow("not an object") << QByteArray("\n[1, 2]") << "2:1" << "a scenario must be a JSON object";
    QTest::newRow("nesting too deep") << ("{\"a\":" + QByteArray(300, '[')) << "1:206" << "nesting too deep";
    QTest::newRow("comment") << QByteArray("{ \"version\": 1 } // note") << "1:18" << "after the end";
}

void TestScenarioIo::syntaxErrors()
{
    QFETCH(QByteArray, document);
    QFETCH(QString, position);
    QFETCH(QString, reason);
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(1));
    const QString m = QString::fromStdString(r.errors[0].message);
    QVERIFY2(m.startsWith(QStringLiteral("test.msts.json:%1: ").arg(position)), qPrintable(m));
    QVERIFY2(m.contains(reason), qPrintable(m));
    QCOMPARE(r.errors[0].line, position.section(u':', 0, 0).toInt());
}

void TestScenarioIo::numberOverflow_data()
{
    QTest::addColumn<QByteArray>("number");
    QTest::addColumn<QByteArray>("replaces");
    QTest::addColumn<QString>("path");
    QTest::newRow("1e999") << QByteArray("1e999") << QByteArray("\"duration_s\": 1500") << "time.duration_s";
    QTest::newRow("-1e999") << QByteArray("-1e999") << QByteArray("\"heading_deg\": 85") << "targets[0].heading_deg";
    QTest::newRow("underflow 1e-999") << QByteArray("1e-999") << QByteArray("\"floor_delay_s\": 0")
                                      << "measurement.floor_delay_s";
    QTest::newRow("400 digits") << QByteArray(400, '9') << QByteArray("\"seed\": 1") << "seed";
    QTest::newRow("array element") << QByteArray("2e308") << QByteArray("[10000, 10000]")
                                   << "receivers[1].position_m[0]";
}

void TestScenarioIo::numberOverflow()
{
    QFETCH(QByteArray, number);
    QFETCH(QByteArray, replaces);
    QFETCH(QString, path);
    QByteArray doc = kExample;
    QVERIFY(doc.contains(replaces));
    const int line = lineOf(doc, replaces);
    QByteArray replacement = replaces;
    const auto at = replacement.lastIndexOf(':');
    if (at >= 0)
        replacement = replacement.left(at + 2) + number;
    else
        replacement = "[" + number + ", 10000]";
    doc.replace(replaces, replacement);
    // Also a second, unrelated error: both are reported.
    doc.replace("\"standoff_m\": 0", "\"standoff_m\": -1");

    const ScenarioLoadResult r = parseScenario(doc, kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(2));
    const QString m = QString::fromStdString(r.errors[0].message);
    QVERIFY2(m.contains(QRegularExpression(QStringLiteral("^test\\.msts\\.json:%1:\\d+: ").arg(line) +
                                           QRegularExpression::escape(path) + ": number out of range")),
             qPrintable(allMessages(r)));
    QVERIFY(m.contains("(got " + QString::fromLatin1(number.left(20))));
    QVERIFY(hasError(r, "policy.standoff_m: must be >= 0 (got -1)"));
}

void TestScenarioIo::duplicateKey()
{
    QByteArray doc = kExample;
    doc.replace("\"seed\": 1,", "\"seed\": 1,\n  \"seed\": 2,");
    const ScenarioLoadResult r = parseScenario(doc, kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(1));
    const int first = lineOf(doc, "\"seed\"");
    QCOMPARE(QString::fromStdString(r.errors[0].message),
             QStringLiteral("test.msts.json:%1:3: seed: duplicate key (first at line %2)").arg(first + 1).arg(first));

    // In a nested object too.
    doc = kExample;
    doc.replace("\"name\": \"mia\",", "\"name\": \"mia\", \"name\": \"mii\",");
    QVERIFY(hasError(parseScenario(doc, kSource, policyNames()), "policy.name: duplicate key"));
}

void TestScenarioIo::booleanIsNotANumber()
{
    QByteArray doc = kExample;
    doc.replace("\"gain_db\": 30", "\"gain_db\": true");
    ScenarioLoadResult r = parseScenario(doc, kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(1));
    QVERIFY2(hasError(r, "receivers[0].gain_db: must be a number (got true)"), qPrintable(allMessages(r)));

    doc = kExample;
    doc.replace("\"speed_mps\": 100", "\"speed_mps\": \"100\"");
    r = parseScenario(doc, kSource, policyNames());
    QVERIFY2(hasError(r, R"(targets[0].speed_mps: must be a number (got "100"))"), qPrintable(allMessages(r)));
}

void TestScenarioIo::errorsAreCollected()
{
    const ScenarioLoadResult r =
        parseScenario(editedDocument(kExample, {"receivers[1].speed_mps=-3", "policy.name=\"foo\"",
                                                "targets[0].weight=0", "transmitters[0].colour=1"}),
                      kSource, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(4));
    QVERIFY(hasError(r, "receivers[1].speed_mps: must be in (0, 1000] (got -3)"));
    QVERIFY(hasError(r, "policy.name: unknown policy"));
    QVERIFY(hasError(r, "targets[0].weight: must be > 0"));
    QVERIFY(hasError(r, "transmitters[0].colour: unknown key"));
    // In the order of the file.
    for (std::size_t i = 1; i < r.errors.size(); ++i)
        QVERIFY(r.errors[i - 1].line <= r.errors[i].line);
}

void TestScenarioIo::semanticErrorHasLine()
{
    QByteArray doc = kExample;
    doc.replace("\"speed_mps\": 113.13708498984761", "\"speed_mps\": -3");
    const int line = lineOf(doc, "\"speed_mps\": -3");
    const ScenarioLoadResult r = parseScenario(doc, "paper.msts.json", policyNames());
    QCOMPARE(r.errors.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(r.errors[0].message),
             QStringLiteral("paper.msts.json:%1: receivers[0].speed_mps: must be in (0, 1000] (got -3)").arg(line));
    QCOMPARE(r.errors[0].line, line);
    QCOMPARE(r.errors[0].keyPath, std::string("receivers[0].speed_mps"));

    // A missing key is reported at its object.
    doc = kExample;
    doc.replace("{ \"name\": \"UAV 2\", ", "{ ");
    const ScenarioLoadResult missing = parseScenario(doc, "paper.msts.json", policyNames());
    QCOMPARE(missing.errors.size(), std::size_t(1));
    QCOMPARE(missing.errors[0].line, lineOf(doc, "\"position_m\": [10000, 10000]"));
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
    QTest::newRow("whole object") << "policy={\"horizon_steps\": 2}"
                                  << "--set policy={\"horizon_steps\": 2}: policy.horizon_steps: receding horizon";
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

void TestScenarioIo::validateScenarioInCode()
{
    const ScenarioLoadResult r = parseScenario(kExample, kSource, policyNames());
    QVERIFY(r.ok());
    QVERIFY(validateScenario(*r.scenario, policyNames()).empty());
    Scenario s = *r.scenario;
    s.receivers[1].speedMps = -3;
    s.receivers[1].name = "UAV 1";
    const auto errors = validateScenario(s, policyNames());
    QCOMPARE(errors.size(), std::size_t(2));
    QVERIFY2(errors[0].message.find("receivers[1].name: duplicate name") != std::string::npos ||
                 errors[1].message.find("receivers[1].name: duplicate name") != std::string::npos,
             errors[0].message.c_str());
    for (const ScenarioError &e : errors)
        QVERIFY2(e.message.starts_with("scenario:"), e.message.c_str());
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

namespace {

const std::string kTooLarge = ": the file is too large for a scenario (more than 67108864 bytes)";

// Writes to a FIFO from a thread: `content`, then (if endless) zeros until the reader closes it.
// Counts the bytes the reader took.
class FifoWriter {
public:
    FifoWriter(const QString &path, QByteArray content, bool endless)
        : m_thread([this, path, content = std::move(content), endless] {
              const int fd = ::open(path.toLocal8Bit().constData(), O_WRONLY); // waits for the reader
              if (fd < 0)
                  return;
              const QByteArray zeros(1 << 16, '\0');
              const QByteArray *chunk = &content;
              for (;;) {
                  const ssize_t n = ::write(fd, chunk->constData(), static_cast<std::size_t>(chunk->size()));
                  if (n <= 0)
                      break; // EPIPE: the reader closed its end
                  m_written += n;
                  if (!endless && m_written >= content.size())
                      break;
                  chunk = &zeros;
              }
              ::close(fd);
          })
    {
    }
    ~FifoWriter() { join(); }
    void join()
    {
        if (m_thread.joinable())
            m_thread.join();
    }
    qint64 written() const { return m_written; }

private:
    std::atomic<qint64> m_written{0};
    std::thread m_thread;
};

} // namespace

void TestScenarioIo::streamLargerThanTheLimit_data()
{
    QTest::addColumn<bool>("fifo");
    QTest::newRow("/dev/zero (a character device, size 0)") << false;
    QTest::newRow("a FIFO that never ends") << true;
}

void TestScenarioIo::streamLargerThanTheLimit()
{
    // size() is 0 for these: the limit must count the bytes read (issue 8: /dev/zero grew past
    // 4.8 GB). Reading stops just past the limit: the writer of the FIFO is cut off there.
    QFETCH(bool, fifo);
    ::signal(SIGPIPE, SIG_IGN); // the FIFO's writer sees EPIPE instead
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    std::string path = "/dev/zero";
    std::unique_ptr<FifoWriter> writer;
    if (fifo) {
        path = dir.filePath("endless.msts.json").toStdString();
        QCOMPARE(::mkfifo(path.c_str(), 0600), 0);
        writer = std::make_unique<FifoWriter>(QString::fromStdString(path), QByteArray("{ \"format\": \""), true);
    }
    const ScenarioLoadResult r = loadScenarioFile(path, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(1));
    QCOMPARE(r.errors[0].message, path + kTooLarge);
    if (writer) {
        writer->join();
        // At most the limit + 1 read, plus what the pipe buffered and one chunk in flight.
        QVERIFY2(writer->written() <= 64 * 1024 * 1024 + (2 << 20), qPrintable(QString::number(writer->written())));
        QVERIFY(writer->written() > 64 * 1024 * 1024);
    }
}

void TestScenarioIo::loadsFromAFifo()
{
    // A stream within the limit loads like a file (bash: msts validate <(generate-scenario)).
    ::signal(SIGPIPE, SIG_IGN);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath("pipe.msts.json").toStdString();
    QCOMPARE(::mkfifo(path.c_str(), 0600), 0);
    FifoWriter writer(QString::fromStdString(path), kMinimal, false);
    const ScenarioLoadResult r = loadScenarioFile(path, policyNames());
    QVERIFY2(r.ok(), qPrintable(allMessages(r)));
    QCOMPARE(r.scenario->receivers.front().name, std::string("Rx"));
    writer.join();
    QCOMPARE(writer.written(), kMinimal.size());
}

void TestScenarioIo::longKeyIsShortenedInMessages_data()
{
    // A key of 1 MiB: the message names its start and its length, in a line of sane length, and
    // no suggestion is computed for it (the "did you mean" table was per candidate and key length).
    const QByteArray key = "speed_" + QByteArray(1 << 20, 'x');
    const QByteArray shown = "speed_" + QByteArray(54, 'x') + "... (1048582 bytes)";
    QTest::addColumn<QByteArray>("document");
    QTest::addColumn<QString>("expected");
    QByteArray top = kMinimal;
    top.replace("\"version\": 1,", "\"version\": 1,\n  \"" + key + "\": 1,");
    QTest::newRow("unknown top-level key") << top
                                          << QString::fromLatin1(QByteArray(kSource) + ":4: " + shown +
                                                                 ": unknown key (known here: format, version, name, ");
    QByteArray inner = kMinimal;
    inner.replace("\"name\": \"Rx\",", "\"name\": \"Rx\", \"" + key + "\": 1,");
    QTest::newRow("unknown key of a receiver")
        << inner << QString::fromLatin1(QByteArray(kSource) + ":5: receivers[0]." + shown + ": unknown key (known here: name, ");
    QByteArray duplicate = kMinimal;
    duplicate.replace("\"version\": 1,", "\"version\": 1,\n  \"" + key + "\": 1,\n  \"" + key + "\": 2,");
    QTest::newRow("duplicate key") << duplicate
                                   << QString::fromLatin1(QByteArray(kSource) + ":5:3: " + shown + ": duplicate key (first at line 4)");
    QByteArray syntax = kMinimal;
    syntax.replace("\"version\": 1,", "\"version\": 1,\n  \"" + key + "\" 1,");
    QTest::newRow("syntax error after the key")
        << syntax << QString::fromLatin1(QByteArray(kSource) + ":4:1048588: expected ':' after the key \"speed_xxx");
}

void TestScenarioIo::longKeyIsShortenedInMessages()
{
    QFETCH(QByteArray, document);
    QFETCH(QString, expected);
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QVERIFY(!r.ok());
    for (const ScenarioError &e : r.errors)
        QVERIFY2(e.message.size() < 300, e.message.substr(0, 300).c_str());
    QVERIFY2(std::any_of(r.errors.begin(), r.errors.end(),
                         [&](const ScenarioError &e) { return QString::fromStdString(e.message).startsWith(expected); }),
             qPrintable(allMessages(r)));
    QVERIFY(!allMessages(r).contains("did you mean"));
}

void TestScenarioIo::largeContainers_data()
{
    // A million elements is read (and rejected where the schema says so, by content); beyond
    // 2^20 elements or keys no scenario can be, and the scan stops there.
    const auto zeros = [](qsizetype n) {
        QByteArray a = "[";
        a.reserve(2 * n + 2);
        for (qsizetype i = 0; i < n; ++i)
            a += i ? ",0" : "0";
        return a + "]";
    };
    const auto keys = [](qsizetype n) {
        QByteArray o = "{";
        for (qsizetype i = 0; i < n; ++i)
            o += (i ? ",\"k" : "\"k") + QByteArray::number(i) + "\":0";
        return o + "}";
    };
    QTest::addColumn<QByteArray>("document");
    QTest::addColumn<QString>("expected");
    QByteArray list = kMinimal;
    list.replace("\"transmitters\": [ { \"name\": \"Tx\", \"position_m\": [0, 0] } ]", "\"transmitters\": " + zeros(1000000));
    QTest::newRow("a million transmitters")
        << list << QString(kSource) + ":4: transmitters: must list 1 to 16 transmitters (got 1000000)";
    QTest::newRow("a million transmitters, element errors")
        << list << QString(kSource) + ":4: transmitters[15]: must be a transmitter object (got 0)";
    QByteArray seed = kMinimal;
    seed.replace("\"version\": 1,", "\"version\": 1, \"seed\": " + zeros(1000000) + ",");
    QTest::newRow("a million-element seed") << seed << QString(kSource) + ":3: seed: must be a number (got [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,...)";
    QByteArray tooLong = kMinimal;
    tooLong.replace("\"version\": 1,", "\"version\": 1, \"seed\": " + zeros((1 << 20) + 1) + ",");
    QTest::newRow("2^20 + 1 elements") << tooLong
                                       << QString(kSource) + ":3:25: seed: an array of more than 1048576 elements; no scenario holds one that large";
    QByteArray manyKeys = kMinimal;
    manyKeys.replace("\"version\": 1,", "\"version\": 1, \"time\": " + keys((1 << 20) + 1) + ",");
    QTest::newRow("2^20 + 1 keys") << manyKeys
                                   << QString(kSource) + ":3:25: time: an object of more than 1048576 keys; no scenario holds one that large";
}

void TestScenarioIo::largeContainers()
{
    QFETCH(QByteArray, document);
    QFETCH(QString, expected);
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QVERIFY(!r.ok());
    QVERIFY2(r.errors.size() <= 20, qPrintable(QString::number(r.errors.size())));
    QVERIFY2(std::any_of(r.errors.begin(), r.errors.end(),
                         [&](const ScenarioError &e) { return QString::fromStdString(e.message) == expected; }),
             qPrintable(allMessages(r)));
}

void TestScenarioIo::manyErrorsAreCounted()
{
    // 1000 unknown keys: the first 100 errors are listed, the rest counted in one line.
    QByteArray document = kMinimal;
    QByteArray keys;
    for (int i = 0; i < 1000; ++i)
        keys += "\"colour" + QByteArray::number(i) + "\": 1, ";
    document.replace("\"version\": 1,", "\"version\": 1, " + keys);
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QCOMPARE(r.errors.size(), std::size_t(101));
    QVERIFY2(r.errors[0].message.starts_with(std::string(kSource) + ":3: colour"), r.errors[0].message.c_str());
    QCOMPARE(r.errors.back().message, std::string(kSource) + ": 900 more errors not listed");
}

QByteArray millionZeros()
{
    QByteArray a = "[0";
    a.reserve(2 * 1000000 + 2);
    for (int i = 1; i < 1000000; ++i)
        a += ",0";
    return a + "]";
}

void TestScenarioIo::valuesOfUnknownKeysAreNotKept()
{
    // Eight million values under unknown keys (more than a document may hold where it is read),
    // at the top and in a receiver: each key is reported, and so is an error after them.
    const QByteArray zeros = millionZeros();
    QByteArray document = kMinimal;
    QByteArray top;
    for (int i = 0; i < 7; ++i)
        top += "\"bulk" + QByteArray::number(i) + "\": " + zeros + ",\n";
    document.replace("\"version\": 1,", "\"version\": 1,\n" + top + "\"seed\": -1,");
    document.replace("\"name\": \"Rx\",", "\"name\": \"Rx\", \"samples\": " + zeros + ",");
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QCOMPARE(r.errors.size(), std::size_t(9));
    for (int i = 0; i < 7; ++i)
        QVERIFY2(r.errors[i].message.starts_with(std::string(kSource) + ":" + std::to_string(4 + i) + ": bulk" +
                                                 std::to_string(i) + ": unknown key"),
                 r.errors[i].message.c_str());
    QVERIFY2(r.errors[7].message.starts_with(std::string(kSource) + ":11: seed: "), r.errors[7].message.c_str());
    QVERIFY2(r.errors[8].message.starts_with(std::string(kSource) + ":13: receivers[0].samples: unknown key"),
             r.errors[8].message.c_str());
}

void TestScenarioIo::tooManyValues()
{
    // Five million values where the schema reads (the elements of receivers' positions): the scan
    // stops at the 4194305th value of the document, naming its key path.
    const QByteArray zeros = millionZeros();
    QByteArray receivers = "\"receivers\": [";
    for (int i = 0; i < 5; ++i)
        receivers += (i ? ", { \"position_m\": " : "{ \"position_m\": ") + zeros + " }";
    QByteArray document = kMinimal;
    document.replace("\"receivers\": [ { \"name\": \"Rx\", \"position_m\": [1000, 0] } ]", receivers + "]");
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QCOMPARE(r.errors.size(), std::size_t(1));
    // Values before it: the document, format, version, transmitters, its object, name, position_m
    // and its 2 elements (9), receivers, then per receiver its object, position_m and 10^6 zeros.
    const qsizetype before = 9 + 1 + 4 * (2 + 1000000) + 2;
    const qsizetype index = (qsizetype(1) << 22) - before; // the element of receivers[4] beyond
    QCOMPARE(QString::fromStdString(r.errors[0].message).section(": ", 1),
             QString("receivers[4].position_m[%1]: more than 4194304 values in the document; no scenario holds that "
                     "many").arg(index));
}

QTEST_GUILESS_MAIN(TestScenarioIo)
#include "tst_scenarioio.moc"
