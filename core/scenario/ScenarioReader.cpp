#include "scenario/ScenarioReader.h"

#include "scenario/JsonFieldReader.h"
#include "scenario/ScenarioRules.h"
#include "scenario/ScenarioSchema.h"

#include <QJsonArray>
#include <QJsonValue>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace msts::scenariofile {
namespace {

using O = SchemaObject;

const FieldSchema &field(SchemaObject object, std::string_view key) { return schemaField(object, key); }

// The most elements a list of the document may hold.
int listLimit(std::string_view key) { return static_cast<int>(field(O::Document, key).range.hi); }

class ScenarioReader : public JsonFieldReader {
  public:
    explicit ScenarioReader(const std::vector<std::string> &policies) : m_policies(policies) {}

    // Reads the whole document; the result is meaningful only when no issues were found.
    Scenario read(const QJsonObject &root, const std::string &defaultName)
    {
        Scenario s;
        if (!readHeader(root))
            return s; // another format or version: the rest would only add noise
        checkKeys(root, std::string(), keysOf(SchemaObject::Document));

        s.name = defaultName;
        readFields(root, std::string(), O::Document, &s, [&](const FieldSchema &f) {
            if (f.key == "seed")
                readSeed(root, s);
            return f.key == "format" || f.key == "version" || f.key == "seed"; // the header: read first
        });

        if (const auto o = section(root, "time"))
            readSection(*o, "time", O::Time, s);
        report(stepCountIssue(s.time));

        if (const auto o = section(root, "environment"))
            readSection(*o, "environment", O::Environment, s);

        if (const auto o = section(root, "measurement")) {
            checkKeys(*o, "measurement", keysOf(SchemaObject::Measurement));
            readFields(*o, "measurement", O::Measurement, &s, [&](const FieldSchema &f) {
                if (f.key != "kind")
                    return false;
                std::string kind;
                if (readChoice(*o, "measurement", "kind", kMeasurementKindNames, kind))
                    s.measurement.kind = *measurementKindNamed(kind);
                return true;
            });
        }

        readList(root, "transmitters", "transmitter", listLimit("transmitters"),
                 [&](const QJsonObject &o, const std::string &p) { s.transmitters.push_back(readTransmitter(o, p)); });
        readList(root, "receivers", "receiver", listLimit("receivers"),
                 [&](const QJsonObject &o, const std::string &p) { s.receivers.push_back(readReceiver(o, p)); });
        readList(root, "targets", "target", listLimit("targets"),
                 [&](const QJsonObject &o, const std::string &p) { s.targets.push_back(readTarget(o, p)); });
        checkUniqueNames();

        if (const auto o = section(root, "airspace"))
            readAirspace(*o, s);

        if (const auto o = section(root, "filter")) {
            checkKeys(*o, "filter", keysOf(SchemaObject::Filter));
            readFields(*o, "filter", O::Filter, &s, [&](const FieldSchema &f) {
                if (f.key != "initial_estimate")
                    return false;
                if (const auto v = member(*o, "initial_estimate"))
                    readInitialEstimate(*v, "filter.initial_estimate", s.filter.initialEstimate);
                return true;
            });
        }

        if (const auto o = section(root, "policy"))
            readPolicy(*o, root, s);

        if (const auto o = section(root, "metrics"))
            readSection(*o, "metrics", O::Metrics, s);
        // The starts against the airspace need every other value valid (MODEL.md 11.2).
        if (issues.empty() && unlisted == 0)
            for (Issue &issue : airspaceStartIssues(s))
                report(std::move(issue));
        return s;
    }

  private:
    const std::vector<std::string> &m_policies;               // the names policy.name may take
    std::vector<std::pair<std::string, std::string>> m_names; // (name, key path of the name)

    // Reads field f of o into its member of target (FieldSchema::member): false when it is absent
    // or invalid (then reported).
    bool readMember(const QJsonObject &o, const std::string &path, const FieldSchema &f, void *target)
    {
        const Member &m = f.member;
        if (f.required && (m.number || m.integer) && !member(o, f.key)) {
            error(childPath(path, f.key), "required key is missing (a number " + f.range.text() +
                                              (f.unit.empty() ? "" : " in " + std::string(f.unit)) + ")");
            return false;
        }
        if (m.number)
            return readNumber(o, path, f, *m.number(target));
        if (m.integer)
            return readInteger(o, path, f, *m.integer(target));
        if (m.boolean)
            return readBool(o, path, f.key, *m.boolean(target));
        if (m.text)
            return readString(o, path, f.key, *m.text(target));
        if (m.point)
            return readVec2(o, path, f, *m.point(target), f.required);
        if (m.quadruple)
            return readVec4(o, path, f, *m.quadruple(target));
        throw std::logic_error("scenario schema: " + childPath(path, f.key) + " has no member and is not read by hand");
    }

    // Reads the fields of `object` in the schema's order: by hand where byHand(field) does so (it
    // returns true for the fields it took), else into their members of target.
    template <typename ByHand>
    void readFields(const QJsonObject &o, const std::string &path, SchemaObject object, void *target, ByHand byHand)
    {
        for (const FieldSchema &f : scenarioSchema())
            if (f.object == object && f.type != FieldType::Section && f.type != FieldType::List && !byHand(f))
                readMember(o, path, f, target);
    }

    // A section whose fields are all plain members of the scenario.
    void readSection(const QJsonObject &o, const std::string &key, SchemaObject object, Scenario &s)
    {
        checkKeys(o, key, keysOf(object));
        readFields(o, key, object, &s, [](const FieldSchema &) { return false; });
    }

    void readSeed(const QJsonObject &root, Scenario &s)
    {
        const auto v = member(root, "seed");
        double seed = 0.0;
        if (!v || !number(*v, "seed", seed))
            return;
        if (seed != std::trunc(seed) || seed < 0.0 || seed >= 9007199254740992.0)
            error("seed", "must be an integer in [0, 2^53) (got " + describe(*v) + ")");
        else
            s.seed = static_cast<std::uint64_t>(seed);
    }

    // format and version; false when the document is of another format or version.
    bool readHeader(const QJsonObject &root)
    {
        bool sameFormat = true;
        if (const auto v = member(root, "format")) {
            if (!v->isString() || v->toString().toStdString() != kFormat) {
                error("format", "must be " + jsonQuoted(kFormat) + " (got " + describe(*v) + ")");
                sameFormat = false;
            }
        } else {
            error("format", "required key is missing (must be " + jsonQuoted(kFormat) + ")");
        }
        if (const auto v = member(root, "version")) {
            if (!v->isDouble() || v->toDouble() != std::trunc(v->toDouble())) {
                error("version", "must be the integer " + std::to_string(kVersion) + " (got " + describe(*v) + ")");
                sameFormat = false;
            } else if (v->toDouble() != kVersion) {
                error("version", "unsupported version " + describe(*v) + "; this program reads version " +
                                     std::to_string(kVersion));
                sameFormat = false;
            }
        } else {
            error("version", "required key is missing (must be " + std::to_string(kVersion) + ")");
        }
        return sameFormat;
    }

    void readInitialEstimate(const QJsonValue &v, const std::string &path, InitialEstimate &out)
    {
        if (v.isString() && v.toString() == QLatin1StringView(kInitialEstimateWords[0])) {
            out = {InitialEstimateKind::Truth, Vec4::Zero()};
            return;
        }
        if (v.isString() && v.toString() == QLatin1StringView(kInitialEstimateWords[1])) {
            out = {InitialEstimateKind::Perturbed, Vec4::Zero()};
            return;
        }
        if (!v.isArray()) {
            error(path, "must be \"truth\", \"perturbed\" or an array [x, y, vx, vy] (got " + describe(v) + ")");
            return;
        }
        Vec4 value = Vec4::Zero();
        if (!numberArray<4>(v, path, anyNumber(), value, " [x, y, vx, vy]"))
            return;
        // The range is the position's; the velocity may be any number.
        const Range &position = field(O::Filter, "initial_estimate").range;
        bool ok = true;
        for (int i = 0; i < 2; ++i) {
            if (!position.contains(value(i))) {
                error(indexPath(path, i), "must be " + position.text() + " (got " + shortestNumber(value(i)) + ")");
                ok = false;
            }
        }
        if (ok)
            out = {InitialEstimateKind::Explicit, value};
    }

    void readName(const QJsonObject &o, const std::string &path, std::string &out)
    {
        const std::string p = childPath(path, "name");
        const auto v = member(o, "name");
        if (!v) {
            error(p, "required key is missing (a non-empty string)");
            return;
        }
        if (!v->isString()) {
            error(p, "must be a non-empty string (got " + describe(*v) + ")");
            return;
        }
        out = v->toString().toStdString();
        if (out.empty()) {
            error(p, "must not be empty");
            return;
        }
        m_names.emplace_back(out, p);
    }

    void checkUniqueNames()
    {
        for (Issue &issue : duplicateNameIssues(m_names))
            report(std::move(issue));
    }

    // Records a rule's issue, if any.
    void report(std::optional<Issue> issue)
    {
        if (issue)
            error(std::move(issue->path), std::move(issue->message), std::move(issue->related));
    }

    template <typename ReadElement>
    void readList(const QJsonObject &root, std::string_view key, std::string_view noun, int maxCount,
                  ReadElement readElement)
    {
        const std::string path(key);
        const auto v = member(root, key);
        if (!v) {
            error(path, "required key is missing (an array of 1 to " + std::to_string(maxCount) + " " +
                            std::string(noun) + "s)");
            return;
        }
        if (!v->isArray()) {
            error(path, "must be an array of " + std::string(noun) + " objects (got " + describe(*v) + ")");
            return;
        }
        const QJsonArray a = v->toArray();
        if (a.isEmpty() || a.size() > maxCount)
            error(path, "must list 1 to " + std::to_string(maxCount) + " " + std::string(noun) + "s (got " +
                            std::to_string(a.size()) + ")");
        // Elements past the limit are not read: the count is the error there (and a list of a
        // million would otherwise give a million more).
        for (qsizetype i = 0; i < std::min<qsizetype>(a.size(), maxCount); ++i) {
            const std::string p = indexPath(path, i);
            if (!a.at(i).isObject()) {
                error(p, "must be a " + std::string(noun) + " object (got " + describe(a.at(i)) + ")");
                continue;
            }
            readElement(a.at(i).toObject(), p);
        }
    }

    Transmitter readTransmitter(const QJsonObject &o, const std::string &p)
    {
        Transmitter t;
        checkKeys(o, p, keysOf(SchemaObject::Transmitter));
        bool ippOk = true;
        readFields(o, p, O::Transmitter, &t, [&](const FieldSchema &f) {
            if (f.key == "name") {
                readName(o, p, t.name);
            } else if (f.key == "ipp_s") {
                ippOk = readMember(o, p, f, &t) || !member(o, f.key);
            } else if (f.key == "pulse_alpha_per_s") {
                const bool alphaOk = readMember(o, p, f, &t) || !member(o, f.key);
                if (ippOk && alphaOk)
                    report(pulseTrainIssue(t, p));
            } else {
                return false;
            }
            return true;
        });
        return t;
    }

    Receiver readReceiver(const QJsonObject &o, const std::string &p)
    {
        Receiver r;
        checkKeys(o, p, keysOf(SchemaObject::Receiver));
        readFields(o, p, O::Receiver, &r, [&](const FieldSchema &f) {
            if (f.key == "name") {
                readName(o, p, r.name);
            } else if (f.key == "speed_mps") {
                // speed_mps' range depends on `mobile`, read first; when `mobile` itself is
                // invalid (reported), only the weaker rule is checked.
                const bool mobileKnown = readBool(o, p, "mobile", r.mobile) || !member(o, "mobile");
                readNumber(o, p, f.key, receiverSpeedRange(mobileKnown && r.mobile), r.speedMps);
            } else if (f.key != "mobile") { // mobile: read with speed_mps
                return false;
            }
            return true;
        });
        return r;
    }

    Target readTarget(const QJsonObject &o, const std::string &p)
    {
        Target t;
        checkKeys(o, p, keysOf(SchemaObject::Target));
        readFields(o, p, O::Target, &t, [&](const FieldSchema &f) {
            if (f.key == "name") {
                readName(o, p, t.name);
            } else if (f.key == "initial_estimate") {
                if (const auto v = member(o, "initial_estimate")) {
                    InitialEstimate estimate;
                    const std::size_t before = issues.size();
                    readInitialEstimate(*v, childPath(p, "initial_estimate"), estimate);
                    if (issues.size() == before)
                        t.initialEstimate = estimate;
                }
            } else {
                return false;
            }
            return true;
        });
        readManoeuvres(o, p, t);
        return t;
    }

    // targets[i].manoeuvres: optional, an array of manoeuvre objects in time order.
    void readManoeuvres(const QJsonObject &o, const std::string &targetPath, Target &t)
    {
        const auto v = member(o, "manoeuvres");
        if (!v)
            return;
        const std::string path = childPath(targetPath, "manoeuvres");
        const auto maxCount = static_cast<qsizetype>(field(O::Target, "manoeuvres").range.hi);
        if (!v->isArray()) {
            error(path, "must be an array of manoeuvre objects (got " + describe(*v) + ")");
            return;
        }
        const QJsonArray a = v->toArray();
        if (a.size() > maxCount)
            error(path, "must list at most " + std::to_string(maxCount) + " manoeuvres (got " +
                            std::to_string(a.size()) + ")");
        for (qsizetype i = 0; i < std::min(a.size(), maxCount); ++i) {
            const std::string p = indexPath(path, i);
            if (!a.at(i).isObject()) {
                error(p, "must be a manoeuvre object (got " + describe(a.at(i)) + ")");
                continue;
            }
            const QJsonObject mo = a.at(i).toObject();
            checkKeys(mo, p, keysOf(O::Manoeuvre));
            Manoeuvre m;
            const std::size_t before = issues.size() + unlisted;
            readFields(mo, p, O::Manoeuvre, &m, [](const FieldSchema &) { return false; });
            t.manoeuvres.push_back(m);
            if (issues.size() + unlisted == before) // the rules between fields only on valid fields
                report(manoeuvreIssue(t.manoeuvres, t.manoeuvres.size() - 1, path));
        }
    }

    void readAirspace(const QJsonObject &o, Scenario &s)
    {
        const std::string p = "airspace";
        Airspace &airspace = s.airspace;
        checkKeys(o, p, keysOf(O::Airspace));
        readFields(o, p, O::Airspace, &s, [](const FieldSchema &) { return false; }); // min_separation_m
        if (const auto v = member(o, "no_fly")) {
            const std::string path = childPath(p, "no_fly");
            const auto maxCount = static_cast<qsizetype>(field(O::Airspace, "no_fly").range.hi);
            if (!v->isArray()) {
                error(path, "must be an array of zone objects (got " + describe(*v) + ")");
            } else {
                const QJsonArray a = v->toArray();
                if (a.size() > maxCount)
                    error(path, "must list at most " + std::to_string(maxCount) + " zones (got " +
                                    std::to_string(a.size()) + ")");
                for (qsizetype i = 0; i < std::min(a.size(), maxCount); ++i) {
                    const std::string zp = indexPath(path, i);
                    if (!a.at(i).isObject()) {
                        error(zp, "must be a zone object (got " + describe(a.at(i)) + ")");
                        continue;
                    }
                    if (auto zone = readZone(a.at(i).toObject(), zp))
                        airspace.noFly.push_back(std::move(*zone));
                }
            }
        }
        if (const auto v = member(o, "keep_in")) {
            const std::string path = childPath(p, "keep_in");
            if (!v->isObject())
                error(path, "must be a zone object (got " + describe(*v) + ")");
            else
                airspace.keepIn = readZone(v->toObject(), path);
        }
        for (Issue &issue : duplicateZoneNameIssues(airspace))
            report(std::move(issue));
    }

    // A zone: a name and exactly one of circle and polygon_m; nothing when it is invalid.
    std::optional<Zone> readZone(const QJsonObject &o, const std::string &path)
    {
        checkKeys(o, path, keysOf(O::Zone));
        const std::size_t before = issues.size() + unlisted;
        Zone zone;
        readZoneName(o, path, zone.name);
        const auto circle = member(o, "circle");
        const auto polygon = member(o, "polygon_m");
        if (circle && polygon) {
            error(path, "must have exactly one of \"circle\" and \"polygon_m\" (got both)");
        } else if (!circle && !polygon) {
            error(path, "must have a \"circle\" or a \"polygon_m\"");
        } else if (circle) {
            const std::string cp = childPath(path, "circle");
            if (!circle->isObject()) {
                error(cp, "must be an object {\"centre_m\": [x, y], \"radius_m\": r} (got " + describe(*circle) + ")");
            } else {
                checkKeys(circle->toObject(), cp, keysOf(O::ZoneCircle));
                ZoneCircle c;
                readFields(circle->toObject(), cp, O::ZoneCircle, &c, [](const FieldSchema &) { return false; });
                zone.circle = c;
            }
        } else {
            readPolygon(*polygon, childPath(path, "polygon_m"), zone.polygonM);
        }
        if (issues.size() + unlisted != before)
            return std::nullopt;
        if (auto issue = zonePolygonIssue(zone, path)) {
            report(std::move(issue));
            return std::nullopt;
        }
        return zone;
    }

    void readZoneName(const QJsonObject &o, const std::string &path, std::string &out)
    {
        const std::string p = childPath(path, "name");
        const auto v = member(o, "name");
        if (!v)
            error(p, "required key is missing (a non-empty string)");
        else if (!v->isString() || v->toString().isEmpty())
            error(p, "must be a non-empty string (got " + describe(*v) + ")");
        else
            out = v->toString().toStdString();
    }

    void readPolygon(const QJsonValue &v, const std::string &path, std::vector<Vec2> &out)
    {
        const Range count = field(O::Zone, "polygon_m").range;
        if (!v.isArray()) {
            error(path, "must be an array of [x, y] vertices (got " + describe(v) + ")");
            return;
        }
        const QJsonArray a = v.toArray();
        if (!count.contains(static_cast<double>(a.size()))) {
            error(path, "must list " + shortestNumber(count.lo) + " to " + shortestNumber(count.hi) +
                            " vertices (got " + std::to_string(a.size()) + ")");
            return;
        }
        const Range &position = field(O::ZoneCircle, "centre_m").range;
        for (qsizetype i = 0; i < a.size(); ++i) {
            Vec2 vertex = Vec2::Zero();
            if (numberArray<2>(a.at(i), indexPath(path, i), position, vertex, " [x, y]"))
                out.push_back(vertex);
        }
    }

    void readPolicy(const QJsonObject &o, const QJsonObject &root, Scenario &s)
    {
        const std::string p = "policy";
        checkKeys(o, p, keysOf(SchemaObject::Policy));
        bool gridOk = true;
        readFields(o, p, O::Policy, &s, [&](const FieldSchema &f) {
            if (f.key == "name") {
                readPolicyName(o, s);
            } else if (f.key == "ecm_weights") {
                readEcmWeights(o, s);
            } else if (f.key == "solver") {
                std::string solver;
                if (readChoice(o, p, "solver", kSolverNames, solver))
                    s.policy.solver = *solverNamed(solver);
            } else if (f.key == "grid_points") {
                gridOk = readMember(o, p, f, &s) || !member(o, "grid_points");
            } else if (f.key == "mia_samples") {
                readMiaSamples(o, root, s);
            } else if (f.key == "horizon_steps") {
                int horizon = 1;
                if (readInteger(o, p, f, horizon))
                    s.policy.horizonSteps = horizon;
            } else {
                return false;
            }
            return true;
        });
        if (gridOk)
            report(gridCostIssue(s));
        report(horizonIssue(s.policy));
    }

    void readPolicyName(const QJsonObject &o, Scenario &s)
    {
        const auto v = member(o, "name");
        if (!v)
            return;
        const std::vector<std::string> &known = m_policies;
        const std::string name = v->isString() ? v->toString().toStdString() : std::string();
        if (!v->isString() || std::find(known.begin(), known.end(), name) == known.end())
            error("policy.name", "unknown policy " + describe(*v) + " (known: " + joinNames(known) + ")");
        else
            s.policy.name = name;
    }

    void readEcmWeights(const QJsonObject &o, Scenario &s)
    {
        const auto v = member(o, "ecm_weights");
        if (!v)
            return;
        Vec4 w = s.policy.ecmWeights;
        if (numberArray<4>(*v, "policy.ecm_weights", field(O::Policy, "ecm_weights").range, w, "")) {
            if ((w.array() == 0.0).all())
                error("policy.ecm_weights", "must not be all zero (got " + describe(*v) + ")");
            else
                s.policy.ecmWeights = w;
        }
    }

    // "auto", or an integer from 4M + 1 for the M transmitters as listed (a wrong list is
    // reported on its own).
    void readMiaSamples(const QJsonObject &o, const QJsonObject &root, Scenario &s)
    {
        const auto v = member(o, "mia_samples");
        if (!v)
            return;
        const auto tx = member(root, "transmitters");
        const qsizetype m = tx && tx->isArray() ? std::max<qsizetype>(1, tx->toArray().size()) : 1;
        const Range range = miaSamplesRange(static_cast<std::size_t>(m));
        if (v->isString() && v->toString() == QLatin1StringView("auto")) {
            s.policy.miaSamples = 0;
        } else if (!v->isDouble() || !std::isfinite(v->toDouble()) || v->toDouble() != std::trunc(v->toDouble()) ||
                   !range.contains(v->toDouble())) {
            error("policy.mia_samples",
                  "must be \"auto\" or an integer " + range.text() + " (got " + describe(*v) +
                      "); at least 4M + 1 = " + shortestNumber(range.lo) + " for M = " + std::to_string(m) +
                      (m == 1 ? " transmitter" : " transmitters"),
                  {"transmitters"});
        } else {
            s.policy.miaSamples = static_cast<int>(v->toDouble());
        }
    }
};

} // namespace

ReadScenario readScenario(const QJsonObject &root, const std::string &defaultName,
                          const std::vector<std::string> &policies)
{
    ScenarioReader reader(policies);
    ReadScenario result;
    result.scenario = reader.read(root, defaultName);
    result.issues = std::move(reader.issues);
    result.unlisted = reader.unlisted;
    return result;
}

} // namespace msts::scenariofile
