#include "scenario/ScenarioValidator.h"

#include "scenario/ScenarioRules.h"
#include "scenario/ScenarioSchema.h"

#include <QJsonArray>
#include <QJsonValue>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace msts::scenariofile {
namespace {

using O = SchemaObject;

const FieldSchema &field(SchemaObject object, std::string_view key)
{
    return schemaField(object, key);
}

// For the objects checked field by field alone.
bool none(const FieldSchema &)
{
    return false;
}

// Mirrors ScenarioReader: the same traversal, field by field in the schema's order, so that the
// issues come in the same order with the same words.
class ScenarioChecker : public JsonFieldReader {
public:
    explicit ScenarioChecker(const std::vector<std::string> &policies) : m_policies(policies) {}

    void check(const Scenario &s)
    {
        if (static_cast<double>(s.seed) >= 9007199254740992.0)
            error("seed",
                  "must be an integer in [0, 2^53) (got " + describe(QJsonValue(static_cast<qint64>(s.seed))) + ")");
        // The reader keeps the default of a field it refuses, and its step-count rule sees that.
        TimeConfig time = s.time;
        checkFields(std::string("time"), O::Time, &s, [&](const FieldSchema &f) {
            if (!checkMember("time", f, &s))
                (f.key == "step_s" ? time.stepS : time.durationS) =
                    f.key == "step_s" ? TimeConfig{}.stepS : TimeConfig{}.durationS;
            return true;
        });
        report(stepCountIssue(time));
        checkFields("environment", O::Environment, &s, none);
        checkFields("measurement", O::Measurement, &s, [](const FieldSchema &f) { return f.key == "kind"; });
        checkList(s.transmitters, "transmitters", "transmitter",
                  [&](const Transmitter &t, const std::string &p) { checkTransmitter(t, p); });
        checkList(s.receivers, "receivers", "receiver",
                  [&](const Receiver &r, const std::string &p) { checkReceiver(r, p); });
        checkList(s.targets, "targets", "target", [&](const Target &t, const std::string &p) { checkTarget(t, p); });
        for (Issue &issue : duplicateNameIssues(m_names))
            report(std::move(issue));
        checkAirspace(s);
        checkFields("filter", O::Filter, &s, [&](const FieldSchema &f) {
            if (f.key != "initial_estimate")
                return false;
            checkInitialEstimate(s.filter.initialEstimate, "filter.initial_estimate");
            return true;
        });
        checkPolicy(s);
        checkFields("metrics", O::Metrics, &s, none);
        if (issues.empty() && unlisted == 0) // as the reader: on otherwise valid values
            for (Issue &issue : airspaceStartIssues(s))
                report(std::move(issue));
    }

private:
    const std::vector<std::string> &m_policies;
    std::vector<std::pair<std::string, std::string>> m_names; // (name, key path of the name)

    void report(std::optional<Issue> issue)
    {
        if (issue)
            error(std::move(issue->path), std::move(issue->message), std::move(issue->related));
    }

    // A number of the model against a range, as JsonFieldReader::checkedNumber says it.
    bool checkNumber(const std::string &path, double v, const Range &range)
    {
        if (!std::isfinite(v)) {
            error(path, "must be a finite number (got " + describe(QJsonValue(v)) + ")");
            return false;
        }
        if (!range.contains(v)) {
            error(path, "must be " + range.text() + " (got " + describe(QJsonValue(v)) + ")");
            return false;
        }
        return true;
    }

    template <int N> bool checkArray(const std::string &path, const Eigen::Matrix<double, N, 1> &v, const Range &range)
    {
        bool ok = true;
        for (int i = 0; i < N; ++i)
            ok = checkNumber(indexPath(path, i), v(i), range) && ok;
        return ok;
    }

    // Field f of the object at `owner` (the reader's readMember): false when invalid (reported).
    bool checkMember(const std::string &path, const FieldSchema &f, const void *owner)
    {
        void *at = const_cast<void *>(owner); // the accessors only read here
        const Member &m = f.member;
        const std::string p = childPath(path, f.key);
        if (m.number)
            return checkNumber(p, *m.number(at), f.range);
        if (m.integer) {
            const int v = *m.integer(at);
            if (f.range.contains(v))
                return true;
            error(p, "must be an integer " + f.range.text() + " (got " + describe(QJsonValue(v)) + ")");
            return false;
        }
        if (m.point)
            return checkArray<2>(p, *m.point(at), f.range);
        if (m.quadruple)
            return checkArray<4>(p, *m.quadruple(at), f.range);
        return true; // booleans and texts: any value is one
    }

    template <typename ByHand>
    void checkFields(const std::string &path, SchemaObject object, const void *owner, ByHand byHand)
    {
        for (const FieldSchema &f : scenarioSchema())
            if (f.object == object && f.type != FieldType::Section && f.type != FieldType::List && !byHand(f) &&
                f.member.bound())
                checkMember(path, f, owner);
    }

    template <typename Element, typename CheckElement>
    void checkList(const std::vector<Element> &list, std::string_view key, std::string_view noun, CheckElement each)
    {
        const std::string path(key);
        const auto maxCount = static_cast<std::size_t>(field(O::Document, key).range.hi);
        if (list.empty() || list.size() > maxCount)
            error(path, "must list 1 to " + std::to_string(maxCount) + " " + std::string(noun) + "s (got " +
                            std::to_string(list.size()) + ")");
        for (std::size_t i = 0; i < std::min(list.size(), maxCount); ++i)
            each(list[i], indexPath(path, static_cast<qsizetype>(i)));
    }

    void checkName(const std::string &name, const std::string &path)
    {
        const std::string p = childPath(path, "name");
        if (name.empty()) {
            error(p, "must not be empty");
            return;
        }
        m_names.emplace_back(name, p);
    }

    void checkTransmitter(const Transmitter &t, const std::string &p)
    {
        bool ippOk = true;
        checkFields(p, O::Transmitter, &t, [&](const FieldSchema &f) {
            if (f.key == "name") {
                checkName(t.name, p);
            } else if (f.key == "ipp_s") {
                ippOk = checkMember(p, f, &t);
            } else if (f.key == "pulse_alpha_per_s") {
                if (checkMember(p, f, &t) && ippOk)
                    report(pulseTrainIssue(t, p));
            } else {
                return false;
            }
            return true;
        });
    }

    void checkReceiver(const Receiver &r, const std::string &p)
    {
        checkFields(p, O::Receiver, &r, [&](const FieldSchema &f) {
            if (f.key == "name")
                checkName(r.name, p);
            else if (f.key == "speed_mps")
                checkNumber(childPath(p, f.key), r.speedMps, receiverSpeedRange(r.mobile));
            else if (f.key != "mobile")
                return false;
            return true;
        });
    }

    void checkTarget(const Target &t, const std::string &p)
    {
        checkFields(p, O::Target, &t, [&](const FieldSchema &f) {
            if (f.key == "name") {
                checkName(t.name, p);
            } else if (f.key == "initial_estimate") {
                if (t.initialEstimate)
                    checkInitialEstimate(*t.initialEstimate, childPath(p, "initial_estimate"));
            } else {
                return false;
            }
            return true;
        });
        const std::string path = childPath(p, "manoeuvres");
        const auto maxCount = static_cast<std::size_t>(field(O::Target, "manoeuvres").range.hi);
        if (t.manoeuvres.size() > maxCount)
            error(path, "must list at most " + std::to_string(maxCount) + " manoeuvres (got " +
                            std::to_string(t.manoeuvres.size()) + ")");
        for (std::size_t i = 0; i < std::min(t.manoeuvres.size(), maxCount); ++i) {
            const std::size_t before = issues.size() + unlisted;
            checkFields(indexPath(path, static_cast<qsizetype>(i)), O::Manoeuvre, &t.manoeuvres[i], none);
            if (issues.size() + unlisted == before)
                report(manoeuvreIssue(t.manoeuvres, i, path));
        }
    }

    void checkAirspace(const Scenario &s)
    {
        checkFields("airspace", O::Airspace, &s, none);
        const auto maxCount = static_cast<std::size_t>(field(O::Airspace, "no_fly").range.hi);
        if (s.airspace.noFly.size() > maxCount)
            error("airspace.no_fly", "must list at most " + std::to_string(maxCount) + " zones (got " +
                                         std::to_string(s.airspace.noFly.size()) + ")");
        for (std::size_t z = 0; z < std::min(s.airspace.noFly.size(), maxCount); ++z)
            checkZone(s.airspace.noFly[z], indexPath("airspace.no_fly", static_cast<qsizetype>(z)));
        if (s.airspace.keepIn)
            checkZone(*s.airspace.keepIn, "airspace.keep_in");
        for (Issue &issue : duplicateZoneNameIssues(s.airspace))
            report(std::move(issue));
    }

    void checkZone(const Zone &zone, const std::string &path)
    {
        const std::size_t before = issues.size() + unlisted;
        if (zone.name.empty())
            error(childPath(path, "name"), "must be a non-empty string (got \"\")");
        if (zone.circle) {
            checkFields(childPath(path, "circle"), O::ZoneCircle, &*zone.circle, none);
        } else {
            const std::string p = childPath(path, "polygon_m");
            const Range count = field(O::Zone, "polygon_m").range;
            if (!count.contains(static_cast<double>(zone.polygonM.size())))
                error(p, "must list " + shortestNumber(count.lo) + " to " + shortestNumber(count.hi) +
                             " vertices (got " + std::to_string(zone.polygonM.size()) + ")");
            else
                for (std::size_t i = 0; i < zone.polygonM.size(); ++i)
                    checkArray<2>(indexPath(p, static_cast<qsizetype>(i)), zone.polygonM[i],
                                  field(O::ZoneCircle, "centre_m").range);
        }
        if (issues.size() + unlisted == before)
            report(zonePolygonIssue(zone, path));
    }

    // Explicit values: finite, the position within its range (the reader's readInitialEstimate).
    void checkInitialEstimate(const InitialEstimate &e, const std::string &path)
    {
        if (e.kind != InitialEstimateKind::Explicit)
            return;
        if (!checkArray<4>(path, e.value, anyNumber()))
            return;
        const Range &position = field(O::Filter, "initial_estimate").range;
        for (int i = 0; i < 2; ++i)
            if (!position.contains(e.value(i)))
                error(indexPath(path, i), "must be " + position.text() + " (got " + shortestNumber(e.value(i)) + ")");
    }

    void checkPolicy(const Scenario &s)
    {
        const std::string p = "policy";
        bool gridOk = true;
        checkFields(p, O::Policy, &s, [&](const FieldSchema &f) {
            if (f.key == "name") {
                if (std::find(m_policies.begin(), m_policies.end(), s.policy.name) == m_policies.end())
                    error("policy.name", "unknown policy " +
                                             describe(QJsonValue(QString::fromStdString(s.policy.name))) +
                                             " (known: " + joinNames(m_policies) + ")");
            } else if (f.key == "ecm_weights") {
                if (checkArray<4>("policy.ecm_weights", s.policy.ecmWeights, f.range) &&
                    (s.policy.ecmWeights.array() == 0.0).all())
                    error("policy.ecm_weights",
                          "must not be all zero (got " +
                              describe(QJsonArray{s.policy.ecmWeights(0), s.policy.ecmWeights(1),
                                                  s.policy.ecmWeights(2), s.policy.ecmWeights(3)}) +
                              ")");
            } else if (f.key == "solver") {
                // an enumeration: every value is a name
            } else if (f.key == "grid_points") {
                gridOk = checkMember(p, f, &s);
            } else if (f.key == "mia_samples") {
                checkMiaSamples(s);
            } else if (f.key == "horizon_steps") {
                checkMember(p, f, &s);
            } else {
                return false;
            }
            return true;
        });
        if (gridOk)
            report(gridCostIssue(s));
        report(horizonIssue(s.policy));
    }

    void checkMiaSamples(const Scenario &s)
    {
        if (s.policy.miaSamples == 0) // "auto"
            return;
        const std::size_t m = std::max<std::size_t>(1, s.transmitters.size());
        const Range range = miaSamplesRange(m);
        if (range.contains(s.policy.miaSamples))
            return;
        error("policy.mia_samples",
              "must be \"auto\" or an integer " + range.text() + " (got " + describe(QJsonValue(s.policy.miaSamples)) +
                  "); at least 4M + 1 = " + shortestNumber(range.lo) + " for M = " + std::to_string(m) +
                  (m == 1 ? " transmitter" : " transmitters"),
              {"transmitters"});
    }
};

} // namespace

ScenarioIssues checkScenario(const Scenario &scenario, const std::vector<std::string> &policies)
{
    ScenarioChecker checker(policies);
    checker.check(scenario);
    return {std::move(checker.issues), checker.unlisted};
}

} // namespace msts::scenariofile
