// The scenario schema (core/scenario/ScenarioSchema): every bounded number of the table is
// refused just outside its range and accepted just inside it by the reader, with the message
// FORMATS.md shows; the writer writes every object's keys in the table's order and no other;
// enumeration names round-trip; every field bound to a model member reaches inside its object, and
// a changed value of each survives save and load.
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"
#include "scenario/ScenarioSchema.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace msts;
using namespace msts::scenariofile;

namespace {

QByteArray paperScenario()
{
    QFile file(QStringLiteral(MSTS_SOURCE_DIR "/scenarios/paper-2010.msts.json"));
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// The key path of a field's value, or of its first element for arrays of numbers.
std::string valuePath(const FieldSchema &f)
{
    std::string path;
    switch (f.object) {
    case SchemaObject::Document: break;
    case SchemaObject::Transmitter:
    case SchemaObject::Receiver:
    case SchemaObject::Target: path = std::string(objectKey(f.object)) + "[0]."; break;
    case SchemaObject::Manoeuvre:
        path = "targets[0].manoeuvres[0].";
        break;
    default: path = std::string(objectKey(f.object)) + "."; break;
    }
    path += f.key;
    if (f.type == FieldType::Point || f.type == FieldType::Quadruple)
        path += "[0]";
    return path;
}

// The object a field of s belongs to: the scenario for the document and its sections, the first
// element for a list's; and its size, to check that an accessor stays inside it.
std::pair<void *, std::size_t> ownerOf(Scenario &s, SchemaObject object)
{
    switch (object) {
    case SchemaObject::Transmitter: return {&s.transmitters.front(), sizeof(Transmitter)};
    case SchemaObject::Receiver: return {&s.receivers.front(), sizeof(Receiver)};
    case SchemaObject::Target: return {&s.targets.front(), sizeof(Target)};
    case SchemaObject::Manoeuvre: {
        std::vector<Manoeuvre> &manoeuvres = s.targets.front().manoeuvres;
        if (manoeuvres.empty()) // the paper's target has none: give it one
            manoeuvres.push_back({100.0, 30.0, 3.0, 0.0});
        return {&manoeuvres.front(), sizeof(Manoeuvre)};
    }
    case SchemaObject::Zone:
    case SchemaObject::ZoneCircle: {
        std::vector<Zone> &zones = s.airspace.noFly;
        if (zones.empty()) // the paper has no airspace: give it a zone far from everyone
            zones.push_back({"Far", ZoneCircle{Vec2(-5e4, 0.0), 1e3}, {}});
        if (object == SchemaObject::Zone)
            return {&zones.front(), sizeof(Zone)};
        return {&*zones.front().circle, sizeof(ZoneCircle)};
    }
    default: return {&s, sizeof(Scenario)};
    }
}

const void *addressOf(const Member &m, void *owner)
{
    if (m.number)
        return m.number(owner);
    if (m.integer)
        return m.integer(owner);
    if (m.boolean)
        return m.boolean(owner);
    if (m.text)
        return m.text(owner);
    if (m.point)
        return m.point(owner);
    return m.quadruple(owner);
}

// A valid value different from v, within range (1.5 v, v + 1 or the middle of the range).
double otherNumber(double v, const Range &range, bool integer)
{
    const double middle = std::isfinite(range.lo) && std::isfinite(range.hi) ? std::round((range.lo + range.hi) / 2)
                                                                             : v + 1.0;
    for (const double candidate : {v * 1.5, v + 1.0, middle, range.lo + 1.0})
        if (candidate != v && range.contains(candidate) && (!integer || candidate == std::trunc(candidate)))
            return candidate;
    return v;
}

// Changes the value of f in its owner to another valid one.
void changeMember(const FieldSchema &f, void *owner)
{
    const Member &m = f.member;
    if (m.number)
        *m.number(owner) = otherNumber(*m.number(owner), f.range, false);
    else if (m.integer)
        *m.integer(owner) = static_cast<int>(otherNumber(*m.integer(owner), f.range, true));
    else if (m.boolean)
        *m.boolean(owner) = !*m.boolean(owner);
    else if (m.text && f.type == FieldType::Choice) // policy.name: another registered policy
        *m.text(owner) = *m.text(owner) == "mii" ? "ecm" : "mii";
    else if (m.text)
        *m.text(owner) = "changed " + std::string(f.key);
    else if (m.point)
        *m.point(owner) += Vec2(1.5, -2.5);
    else
        *m.quadruple(owner) = 1.5 * *m.quadruple(owner) + Vec4::Constant(0.5);
}

std::string numberText(double v)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

bool mentions(const ScenarioLoadResult &r, const std::string &prefix)
{
    return std::any_of(r.errors.begin(), r.errors.end(),
                       [&](const ScenarioError &e) { return e.message.starts_with(prefix); });
}

std::string allMessages(const ScenarioLoadResult &r)
{
    std::string s;
    for (const ScenarioError &e : r.errors)
        s += e.message + "\n";
    return s;
}

} // namespace

class TestScenarioSchema : public QObject {
    Q_OBJECT
private slots:
    void boundsAreTheReadersChecks_data();
    void boundsAreTheReadersChecks();
    void writerFollowsTheKeyOrder();
    void everyWrittenKeyIsInTheSchema();
    void enumerationNamesRoundTrip();
    void unknownFieldIsAProgrammingError();
    void membersLieInsideTheirObject();
    void everyBoundFieldRoundTrips_data();
    void everyBoundFieldRoundTrips();
    void airspaceRoundTrips();
};

void TestScenarioSchema::boundsAreTheReadersChecks_data()
{
    QTest::addColumn<std::string>("path");
    QTest::addColumn<double>("outside");
    QTest::addColumn<double>("inside");
    QTest::addColumn<std::string>("expected");
    int rows = 0;
    for (const FieldSchema &f : scenarioSchema()) {
        const bool numeric = f.type == FieldType::Number || f.type == FieldType::Integer ||
                             f.type == FieldType::Point || f.type == FieldType::Quadruple;
        if (!numeric || f.object == SchemaObject::Document || f.object == SchemaObject::Manoeuvre ||
            f.object == SchemaObject::ZoneCircle || !f.rule.empty())
            continue; // the document's header and seed, rules that depend on other fields, and the
                      // manoeuvres and zones the paper has none of (tst_scenarioerrors reads theirs)
        const Range &r = f.range;
        const std::string path = valuePath(f);
        const std::string what = f.type == FieldType::Integer ? "must be an integer " : "must be ";
        // A step of a thousandth of the bound's size (at least 1 for integers) past each bound.
        const auto step = [&](double bound) {
            return f.type == FieldType::Integer ? 1.0 : std::max(1e-3, std::abs(bound) * 1e-3);
        };
        if (std::isfinite(r.lo)) {
            const double outside = r.loOpen ? r.lo : r.lo - step(r.lo);
            const double inside = r.loOpen ? r.lo + step(r.lo) : r.lo;
            QTest::addRow("%s below", path.c_str())
                << path << outside << inside << path + ": " + what + r.text() + " (got " + shortestNumber(outside) + ")";
            ++rows;
        }
        if (std::isfinite(r.hi)) {
            const double outside = r.hiOpen ? r.hi : r.hi + step(r.hi);
            const double inside = r.hiOpen ? r.hi - step(r.hi) : r.hi;
            QTest::addRow("%s above", path.c_str())
                << path << outside << inside << path + ": " + what + r.text() + " (got " + shortestNumber(outside) + ")";
            ++rows;
        }
    }
    QVERIFY2(rows >= 30, qPrintable(QString::number(rows))); // the table's bounded numbers, all of them
}

void TestScenarioSchema::boundsAreTheReadersChecks()
{
    QFETCH(std::string, path);
    QFETCH(double, outside);
    QFETCH(double, inside);
    QFETCH(std::string, expected);
    const QByteArray paper = paperScenario();
    QVERIFY(!paper.isEmpty());
    const std::string set = path + "=" + numberText(outside);
    const ScenarioLoadResult refused = parseScenario(paper, "paper", policyNames(), {set});
    QVERIFY2(mentions(refused, "--set " + set + ": " + expected), (expected + "\ngot:\n" + allMessages(refused)).c_str());
    const std::string inSet = path + "=" + numberText(inside);
    const ScenarioLoadResult accepted = parseScenario(paper, "paper", policyNames(), {inSet});
    QVERIFY2(!mentions(accepted, "--set " + inSet + ": " + path + ":"), allMessages(accepted).c_str());
}

void TestScenarioSchema::writerFollowsTheKeyOrder()
{
    const ScenarioLoadResult r = parseScenario(paperScenario(), "paper", policyNames());
    QVERIFY(r.ok());
    Scenario withManoeuvre = *r.scenario; // so that every key is written
    withManoeuvre.targets.front().manoeuvres = {{100.0, 30.0, 3.0, 1.0}};
    withManoeuvre.targets.front().initialEstimate = InitialEstimate{};
    withManoeuvre.airspace.noFly = {{"Far", ZoneCircle{Vec2(-5e4, 0.0), 1e3}, {}}};
    withManoeuvre.airspace.keepIn = Zone{"Area", ZoneCircle{Vec2::Zero(), 1e6}, {}};
    withManoeuvre.airspace.minSeparationM = 100.0;
    const std::string text = serializeScenario(withManoeuvre).toStdString();
    // Each object's keys appear in the table's order, after the key the object sits under.
    for (const SchemaObject object :
         {SchemaObject::Document, SchemaObject::Time, SchemaObject::Environment, SchemaObject::Measurement,
          SchemaObject::Transmitter, SchemaObject::Receiver, SchemaObject::Target, SchemaObject::Manoeuvre,
          SchemaObject::Airspace, SchemaObject::ZoneCircle, SchemaObject::Filter, SchemaObject::Policy,
          SchemaObject::Metrics}) {
        std::size_t at = object == SchemaObject::Document ? 0 : text.find("\"" + std::string(objectKey(object)) + "\": ");
        QVERIFY(at != std::string::npos);
        for (const std::string_view key : keysOf(object)) {
            const std::size_t next = text.find("\"" + std::string(key) + "\": ", at);
            QVERIFY2(next != std::string::npos && next >= at,
                     (std::string(objectKey(object)) + "." + std::string(key) + " out of order").c_str());
            at = next;
        }
    }
}

void TestScenarioSchema::everyWrittenKeyIsInTheSchema()
{
    const ScenarioLoadResult r = parseScenario(paperScenario(), "paper", policyNames());
    QVERIFY(r.ok());
    const QJsonObject root = QJsonDocument::fromJson(serializeScenario(*r.scenario)).object();
    const auto check = [](const QJsonObject &o, SchemaObject object) {
        const KeyList keys = keysOf(object);
        for (const QString &k : o.keys())
            QVERIFY2(std::find(keys.begin(), keys.end(), k.toStdString()) != keys.end(), qPrintable(k));
        // and every field of the table is written (a target's initial_estimate and manoeuvres, and
        // the airspace, only when set)
        for (const std::string_view k : keys)
            QVERIFY2(o.contains(QString::fromLatin1(k.data(), qsizetype(k.size()))) ||
                         (object == SchemaObject::Target && (k == "initial_estimate" || k == "manoeuvres")) ||
                         (object == SchemaObject::Document && k == "airspace"),
                     std::string(k).c_str());
    };
    check(root, SchemaObject::Document);
    check(root["time"].toObject(), SchemaObject::Time);
    check(root["environment"].toObject(), SchemaObject::Environment);
    check(root["measurement"].toObject(), SchemaObject::Measurement);
    check(root["transmitters"].toArray().at(0).toObject(), SchemaObject::Transmitter);
    check(root["receivers"].toArray().at(0).toObject(), SchemaObject::Receiver);
    check(root["targets"].toArray().at(0).toObject(), SchemaObject::Target);
    check(root["filter"].toObject(), SchemaObject::Filter);
    check(root["policy"].toObject(), SchemaObject::Policy);
    check(root["metrics"].toObject(), SchemaObject::Metrics);
}

void TestScenarioSchema::enumerationNamesRoundTrip()
{
    for (const MeasurementKind k : {MeasurementKind::Delay, MeasurementKind::Tdoa})
        QCOMPARE(measurementKindNamed(nameOf(k)), std::optional(k));
    for (const SolverKind k : {SolverKind::Grid, SolverKind::QuasiNewton, SolverKind::Auto})
        QCOMPARE(solverNamed(nameOf(k)), std::optional(k));
    QCOMPARE(solverNamed("newton"), std::optional<SolverKind>());
    QCOMPARE(nameOf(SolverKind::QuasiNewton), std::string_view("quasi-newton"));
    QCOMPARE(nameOf(MeasurementKind::Tdoa), std::string_view("tdoa"));
}

void TestScenarioSchema::unknownFieldIsAProgrammingError()
{
    QVERIFY_THROWS_EXCEPTION(std::logic_error, schemaField(SchemaObject::Receiver, "colour"));
    QCOMPARE(schemaField(SchemaObject::Policy, "grid_points").range.hi, 721.0);
}

void TestScenarioSchema::membersLieInsideTheirObject()
{
    const ScenarioLoadResult r = parseScenario(paperScenario(), "paper", policyNames());
    QVERIFY2(r.ok(), allMessages(r).c_str());
    Scenario s = *r.scenario;
    int bound = 0;
    for (const FieldSchema &f : scenarioSchema()) {
        if (!f.member.bound())
            continue;
        ++bound;
        const auto [owner, size] = ownerOf(s, f.object);
        const auto *at = static_cast<const char *>(addressOf(f.member, owner));
        const auto *begin = static_cast<const char *>(owner);
        QVERIFY2(at >= begin && at < begin + size, qPrintable(QString::fromStdString(valuePath(f))));
    }
    QVERIFY(bound >= 40); // every field but the header, the sections, choices and estimates
}

void TestScenarioSchema::everyBoundFieldRoundTrips_data()
{
    QTest::addColumn<int>("index");
    const auto schema = scenarioSchema();
    for (std::size_t i = 0; i < schema.size(); ++i)
        if (schema[i].member.bound())
            QTest::newRow(valuePath(schema[i]).c_str()) << static_cast<int>(i);
}

// The writer writes what the member holds and the reader reads it back into the same member.
void TestScenarioSchema::everyBoundFieldRoundTrips()
{
    QFETCH(int, index);
    const FieldSchema &f = scenarioSchema()[static_cast<std::size_t>(index)];
    const ScenarioLoadResult r = parseScenario(paperScenario(), "paper", policyNames());
    QVERIFY2(r.ok(), allMessages(r).c_str());
    Scenario changed = *r.scenario;
    if (f.key == "horizon_steps")
        changed.policy.name = "ecm"; // the paper's mia plans no horizon (the rule of horizonIssue)
    changeMember(f, ownerOf(changed, f.object).first);
    QVERIFY(!(changed == *r.scenario));
    const ScenarioLoadResult again = parseScenario(serializeScenario(changed), "paper", policyNames());
    QVERIFY2(again.ok(), allMessages(again).c_str());
    QVERIFY(*again.scenario == changed);
}

// Polygons, circles, the keep-in area and the separation come back as written, to the bit.
void TestScenarioSchema::airspaceRoundTrips()
{
    const ScenarioLoadResult r = parseScenario(paperScenario(), "paper", policyNames());
    QVERIFY(r.ok());
    Scenario s = *r.scenario;
    s.airspace.noFly = {{"Town", {}, {{-5000.0, 20000.0}, {0.0, 25000.0}, {-8000.0, 28000.0 + 1.0 / 3.0}}},
                        {"Restricted A", ZoneCircle{Vec2(5000.0, 30000.0), 4000.0}, {}}};
    s.airspace.keepIn = Zone{"Area", {}, {{-1e5, -1e5}, {1e5, -1e5}, {1e5, 1e5}, {-1e5, 1e5}}};
    s.airspace.minSeparationM = 1000.0;
    const QByteArray text = serializeScenario(s);
    const ScenarioLoadResult again = parseScenario(text, "paper", policyNames());
    QVERIFY2(again.ok(), allMessages(again).c_str());
    QVERIFY(again.scenario->airspace == s.airspace);
    QVERIFY(*again.scenario == s);
    QVERIFY(text.contains("[-8000, 28000.333333333332]")); // a vertex a line, in the shortest exact form
}

QTEST_GUILESS_MAIN(TestScenarioSchema)
#include "tst_scenarioschema.moc"
