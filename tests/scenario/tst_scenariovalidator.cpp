// validateScenario checks the model's values directly (ScenarioValidator); a file's checks are
// the reader's. The two must agree: for the paper scenario broken in each of many ways (every
// bounded field just outside its range, NaN and infinity, each rule between fields, list sizes,
// names, the policy), the direct checks give exactly the issues (key path, message, related keys,
// order) that the reader gives for the same scenario as JSON.
#include "TestSupport.h"
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"
#include "scenario/ScenarioReader.h"
#include "scenario/ScenarioSchema.h"
#include "scenario/ScenarioValidator.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using namespace msts;
using namespace msts::scenariofile;

namespace {

using Breakage = std::function<void(Scenario &)>;

struct Case {
    std::string name;
    Breakage breakIt;
};

// The owner of a field in s (the first element of a list), as the schema's accessors take it.
void *ownerOf(Scenario &s, SchemaObject object)
{
    switch (object) {
    case SchemaObject::Transmitter:
        return &s.transmitters.front();
    case SchemaObject::Receiver:
        return &s.receivers.front();
    case SchemaObject::Target:
        return &s.targets.front();
    case SchemaObject::Manoeuvre:
        if (s.targets.front().manoeuvres.empty()) // the paper's target has none: give it one
            s.targets.front().manoeuvres.push_back({100.0, 30.0, 3.0, 0.0});
        return &s.targets.front().manoeuvres.front();
    case SchemaObject::ZoneCircle:
        if (s.airspace.noFly.empty()) // the paper has no airspace: give it a zone far from everyone
            s.airspace.noFly.push_back({"Far", ZoneCircle{Vec2(-50000.0, -50000.0), 1000.0}, {}});
        return &*s.airspace.noFly.front().circle;
    default:
        return &s;
    }
}

// Sets every number of field f (each element of a vector) to v.
void setField(const FieldSchema &f, Scenario &s, double v)
{
    void *owner = ownerOf(s, f.object);
    const Member &m = f.member;
    if (m.number)
        *m.number(owner) = v;
    else if (m.integer)
        *m.integer(owner) = static_cast<int>(std::clamp(v, -2e9, 2e9));
    else if (m.point)
        *m.point(owner) = Vec2::Constant(v);
    else if (m.quadruple)
        *m.quadruple(owner) = Vec4::Constant(v);
}

std::vector<Case> cases()
{
    std::vector<Case> all;
    for (const FieldSchema &f : scenarioSchema()) {
        const Member &m = f.member;
        if (!(m.number || m.integer || m.point || m.quadruple))
            continue;
        const std::string key = std::string(objectKey(f.object)) + "." + std::string(f.key);
        const Range r = f.range;
        if (std::isfinite(r.lo))
            all.push_back({key + " below", [&f, r](Scenario &s) {
                               setField(f, s, r.lo - (f.member.integer ? 1.0 : 1e-3 * std::max(1.0, std::abs(r.lo))));
                           }});
        if (std::isfinite(r.hi))
            all.push_back({key + " above", [&f, r](Scenario &s) {
                               setField(f, s, r.hi + (f.member.integer ? 1.0 : 1e-3 * std::max(1.0, std::abs(r.hi))));
                           }});
        if (!m.integer) {
            all.push_back(
                {key + " NaN", [&f](Scenario &s) { setField(f, s, std::numeric_limits<double>::quiet_NaN()); }});
            all.push_back(
                {key + " inf", [&f](Scenario &s) { setField(f, s, -std::numeric_limits<double>::infinity()); }});
        }
    }
    all.push_back({"seed 2^53", [](Scenario &s) { s.seed = 9007199254740992ULL; }});
    all.push_back({"steps not whole", [](Scenario &s) { s.time.durationS = 100.5; }});
    all.push_back({"no transmitter", [](Scenario &s) { s.transmitters.clear(); }});
    all.push_back({"65 receivers", [](Scenario &s) {
                       while (s.receivers.size() < 65) {
                           Receiver r = s.receivers.front();
                           r.name = "UAV " + std::to_string(s.receivers.size() + 1);
                           s.receivers.push_back(r);
                       }
                   }});
    all.push_back({"empty name", [](Scenario &s) { s.receivers[1].name.clear(); }});
    all.push_back({"duplicate names", [](Scenario &s) {
                       s.targets.front().name = "UAV 1";
                       s.transmitters.front().name = "UAV 2";
                   }});
    all.push_back({"pulse train short", [](Scenario &s) { s.transmitters.front().pulseAlphaPerS = 5000.0; }});
    all.push_back({"static receiver negative", [](Scenario &s) {
                       s.receivers.front().mobile = false;
                       s.receivers.front().speedMps = -1.0;
                   }});
    all.push_back({"unknown policy", [](Scenario &s) { s.policy.name = "greedy\"one\""; }});
    all.push_back({"zero weights", [](Scenario &s) { s.policy.ecmWeights = Vec4::Zero(); }});
    all.push_back({"manoeuvre does nothing", [](Scenario &s) {
                       s.targets.front().manoeuvres = {{10.0, 5.0, 0.0, 0.0}};
                   }});
    all.push_back({"manoeuvres overlap", [](Scenario &s) {
                       s.targets.front().manoeuvres = {{10.0, 5.0, 2.0, 0.0}, {14.0, 5.0, 0.0, 1.0}};
                   }});
    // The airspace (MODEL.md 11): UAV 1 starts at (10, 20) km, UAV 2 at (10, 10) km.
    const auto square = [](double x, double y, double half) {
        return std::vector<Vec2>{
            {x - half, y - half}, {x + half, y - half}, {x + half, y + half}, {x - half, y + half}};
    };
    all.push_back({"zone polygon bowtie", [](Scenario &s) {
                       s.airspace.noFly.push_back({"Bowtie", {}, {{0.0, 0.0}, {1e3, 1e3}, {1e3, 0.0}, {0.0, 1e3}}});
                   }});
    all.push_back({"zone polygon short", [](Scenario &s) {
                       s.airspace.noFly.push_back({"Two", {}, {{0.0, 0.0}, {1e3, 1e3}}});
                   }});
    all.push_back({"zone vertex NaN", [square](Scenario &s) {
                       s.airspace.noFly.push_back({"NaN", {}, square(-5e4, 0.0, 1e3)});
                       s.airspace.noFly.back().polygonM[2].x() = std::nan("");
                   }});
    all.push_back({"zone names repeat", [square](Scenario &s) {
                       s.airspace.noFly.push_back({"A", {}, square(-5e4, 0.0, 1e3)});
                       s.airspace.keepIn = Zone{"A", ZoneCircle{Vec2::Zero(), 1e6}, {}};
                   }});
    all.push_back({"zone empty name", [](Scenario &s) {
                       s.airspace.noFly.push_back({"", ZoneCircle{Vec2(-5e4, 0.0), 1e3}, {}});
                   }});
    all.push_back({"receiver in polygon", [square](Scenario &s) {
                       s.airspace.noFly.push_back({"Box", {}, square(1e4, 1e4, 1e3)});
                   }});
    all.push_back({"receiver outside keep-in", [](Scenario &s) {
                       s.airspace.keepIn = Zone{"Area", ZoneCircle{Vec2::Zero(), 15000.0}, {}};
                   }});
    all.push_back({"receivers too close", [](Scenario &s) { s.airspace.minSeparationM = 10001.0; }});
    all.push_back({"receiver boxed in", [](Scenario &s) {
                       s.airspace.noFly.push_back({"L", ZoneCircle{Vec2(1e4, 20400.0), 300.0}, {}});
                       s.airspace.noFly.push_back({"R", ZoneCircle{Vec2(1e4, 19600.0), 300.0}, {}});
                   }});
    all.push_back({"grid too costly", [](Scenario &s) {
                       s.policy.solver = SolverKind::Grid;
                       s.policy.gridPoints = 700;
                       for (int i = 0; i < 2; ++i) {
                           Receiver r = s.receivers.front();
                           r.name = "extra " + std::to_string(i);
                           s.receivers.push_back(r);
                       }
                   }});
    all.push_back({"mia samples below 4M+1", [](Scenario &s) {
                       s.transmitters.push_back(s.transmitters.front());
                       s.transmitters.back().name = "Base 2";
                       s.policy.miaSamples = 6;
                   }});
    all.push_back({"horizon 51", [](Scenario &s) { s.policy.horizonSteps = 51; }});
    all.push_back({"horizon for random", [](Scenario &s) {
                       s.policy.name = "random";
                       s.policy.horizonSteps = 2;
                   }});
    all.push_back({"explicit estimate far", [](Scenario &s) {
                       s.filter.initialEstimate = {InitialEstimateKind::Explicit, Vec4(2e7, 0.0, 1.0, 1.0)};
                       s.targets.front().initialEstimate =
                           InitialEstimate{InitialEstimateKind::Explicit, Vec4(0.0, 0.0, std::nan(""), 1.0)};
                   }});
    all.push_back({"everything at once", [](Scenario &s) {
                       s.time.stepS = -1.0;
                       s.receivers[0].gainDb = 1e9;
                       s.targets[0].rcsM2 = 0.0;
                       s.policy.standoffM = -5.0;
                       s.divergenceM = 0.0;
                   }});
    return all;
}

} // namespace

class TestScenarioValidator : public QObject {
    Q_OBJECT

private slots:
    void directChecksAreTheReaders_data();
    void directChecksAreTheReaders();
    void aValidScenarioHasNoIssue();
};

void TestScenarioValidator::directChecksAreTheReaders_data()
{
    QTest::addColumn<int>("index");
    const std::vector<Case> all = cases();
    for (std::size_t i = 0; i < all.size(); ++i)
        QTest::newRow(all[i].name.c_str()) << static_cast<int>(i);
}

void TestScenarioValidator::directChecksAreTheReaders()
{
    QFETCH(int, index);
    Scenario s = test::paperScenario();
    cases()[static_cast<std::size_t>(index)].breakIt(s);
    const ReadScenario read = readScenario(scenarioToJson(s), s.name, policyNames());
    const ScenarioIssues direct = checkScenario(s, policyNames());
    QVERIFY2(!read.issues.empty(), "the case breaks nothing");
    std::string expected, got;
    for (const Issue &i : read.issues)
        expected += i.path + ": " + i.message + " {" + (i.related.empty() ? "" : i.related.front()) + "}\n";
    for (const Issue &i : direct.issues)
        got += i.path + ": " + i.message + " {" + (i.related.empty() ? "" : i.related.front()) + "}\n";
    QCOMPARE(QString::fromStdString(got), QString::fromStdString(expected));
    QCOMPARE(direct.unlisted, read.unlisted);
}

void TestScenarioValidator::aValidScenarioHasNoIssue()
{
    QVERIFY(checkScenario(test::paperScenario(), policyNames()).issues.empty());
    QVERIFY(validateScenario(test::paperScenario(), policyNames()).empty());
    Scenario atRest = test::paperScenario(); // a receiver that stays put may have speed 0
    atRest.receivers.front().mobile = false;
    atRest.receivers.front().speedMps = 0.0;
    QVERIFY(checkScenario(atRest, policyNames()).issues.empty());
}

QTEST_GUILESS_MAIN(TestScenarioValidator)
#include "tst_scenariovalidator.moc"
