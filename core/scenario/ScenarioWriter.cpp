// The canonical writer (FORMATS.md "Scenario file"): every field resolved, keys in the schema's
// order, numbers in shortest round-trip form, short objects and arrays of scalars on one line.
#include "scenario/ScenarioIo.h"

#include "model/QtStrings.h"
#include "scenario/JsonText.h"
#include "scenario/ScenarioSchema.h"

#include <QJsonArray>

#include <algorithm>

namespace msts {
namespace {

using namespace scenariofile;

bool isScalar(const QJsonValue &v) { return !v.isArray() && !v.isObject(); }

bool isFlat(const QJsonValue &v) // a scalar or an array of scalars
{
    if (v.isObject())
        return false;
    if (!v.isArray())
        return true;
    const QJsonArray a = v.toArray();
    return std::all_of(a.begin(), a.end(), [](const QJsonValue &e) { return isScalar(e); });
}

std::vector<QString> orderedKeys(const QJsonObject &o, std::string_view parentKey)
{
    std::vector<QString> keys;
    for (const std::string_view k : keyOrderFor(parentKey)) {
        const QString key = QString::fromLatin1(k.data(), static_cast<qsizetype>(k.size()));
        if (o.contains(key))
            keys.push_back(key);
    }
    for (auto it = o.constBegin(); it != o.constEnd(); ++it) // anything else, in key order
        if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
            keys.push_back(it.key());
    return keys;
}

constexpr int kIndentStep = 2;
constexpr std::size_t kLineWidth = 100;

// Writes v with all of it on one line.
void writeInline(std::string &out, const QJsonValue &v, std::string_view parentKey)
{
    switch (v.type()) {
    case QJsonValue::Null:
    case QJsonValue::Undefined: out += "null"; return;
    case QJsonValue::Bool: out += v.toBool() ? "true" : "false"; return;
    case QJsonValue::Double: out += jsonNumber(v.toDouble()); return;
    case QJsonValue::String: out += jsonQuoted(v.toString().toStdString()); return;
    case QJsonValue::Array: {
        const QJsonArray a = v.toArray();
        out += "[";
        for (qsizetype i = 0; i < a.size(); ++i) {
            out += i ? ", " : "";
            writeInline(out, a.at(i), parentKey);
        }
        out += "]";
        return;
    }
    case QJsonValue::Object: {
        const QJsonObject o = v.toObject();
        if (o.isEmpty()) {
            out += "{}";
            return;
        }
        const std::vector<QString> keys = orderedKeys(o, parentKey);
        out += "{ ";
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const std::string key = keys[i].toStdString();
            out += (i ? ", " : "") + jsonQuoted(key) + ": ";
            writeInline(out, o.value(keys[i]), key);
        }
        out += " }";
        return;
    }
    }
}

// Writes v indented by indent, starting at column (where the value begins on its line): scalars
// and arrays of scalars on one line, as are objects of such members that fit in kLineWidth.
void writeValue(std::string &out, const QJsonValue &v, int indent, std::size_t column, std::string_view parentKey)
{
    std::string line;
    writeInline(line, v, parentKey);
    const bool flatObject = v.isObject() && [&] {
        const QJsonObject o = v.toObject();
        return std::all_of(o.begin(), o.end(), [](const QJsonValue &m) { return isFlat(m); });
    }();
    if (isFlat(v) || (flatObject && column + line.size() + 1 <= kLineWidth)) {
        out += line;
        return;
    }
    const auto pad = [&](int n) { out.append(static_cast<std::size_t>(n), ' '); };
    if (v.isArray()) {
        const QJsonArray a = v.toArray();
        out += "[\n";
        for (qsizetype i = 0; i < a.size(); ++i) {
            pad(indent + kIndentStep);
            writeValue(out, a.at(i), indent + kIndentStep, static_cast<std::size_t>(indent + kIndentStep), parentKey);
            out += i + 1 < a.size() ? ",\n" : "\n";
        }
        pad(indent);
        out += "]";
        return;
    }
    const QJsonObject o = v.toObject();
    const std::vector<QString> keys = orderedKeys(o, parentKey);
    out += "{\n";
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const std::string key = keys[i].toStdString();
        const std::string prefix = jsonQuoted(key) + ": ";
        pad(indent + kIndentStep);
        out += prefix;
        writeValue(out, o.value(keys[i]), indent + kIndentStep,
                   static_cast<std::size_t>(indent + kIndentStep) + prefix.size(), key);
        out += i + 1 < keys.size() ? ",\n" : "\n";
    }
    pad(indent);
    out += "}";
}

QJsonArray toArray(const Vec2 &v) { return {v.x(), v.y()}; }
QJsonArray toArray(const Vec4 &v) { return {v(0), v(1), v(2), v(3)}; }

QJsonValue toJson(const InitialEstimate &e)
{
    switch (e.kind) {
    case InitialEstimateKind::Truth: return QLatin1StringView(kInitialEstimateWords[0]).toString();
    case InitialEstimateKind::Perturbed: return QLatin1StringView(kInitialEstimateWords[1]).toString();
    case InitialEstimateKind::Explicit: break;
    }
    return toArray(e.value);
}

QString latin(std::string_view text) { return QString::fromLatin1(text.data(), static_cast<qsizetype>(text.size())); }

// The fields of `object` that live in members (FieldSchema::member), read from source: the
// Scenario for the document and its sections, the element for those of the lists.
QJsonObject membersOf(SchemaObject object, const void *source)
{
    void *from = const_cast<void *>(source); // the accessors only read here
    QJsonObject o;
    for (const FieldSchema &f : scenarioSchema()) {
        if (f.object != object || !f.member.bound())
            continue;
        const Member &m = f.member;
        const QString key = latin(f.key);
        if (m.number)
            o.insert(key, *m.number(from));
        else if (m.integer)
            o.insert(key, *m.integer(from));
        else if (m.boolean)
            o.insert(key, *m.boolean(from));
        else if (m.text)
            o.insert(key, qs(*m.text(from)));
        else if (m.point)
            o.insert(key, toArray(*m.point(from)));
        else
            o.insert(key, toArray(*m.quadruple(from)));
    }
    return o;
}

QJsonObject zoneToJson(const Zone &zone)
{
    QJsonObject o = membersOf(SchemaObject::Zone, &zone); // name
    if (zone.circle) {
        o.insert("circle", membersOf(SchemaObject::ZoneCircle, &*zone.circle));
    } else {
        QJsonArray vertices;
        for (const Vec2 &v : zone.polygonM)
            vertices.append(toArray(v));
        o.insert("polygon_m", vertices);
    }
    return o;
}

// airspace: the section's plain members (min_separation_m) and its zones.
QJsonObject airspaceToJson(const Airspace &airspace, QJsonObject o)
{
    if (!airspace.noFly.empty()) {
        QJsonArray noFly;
        for (const Zone &zone : airspace.noFly)
            noFly.append(zoneToJson(zone));
        o.insert("no_fly", noFly);
    }
    if (airspace.keepIn)
        o.insert("keep_in", zoneToJson(*airspace.keepIn));
    return o;
}

} // namespace

QJsonObject scenarioToJson(const Scenario &s)
{
    QJsonArray transmitters;
    for (const Transmitter &t : s.transmitters)
        transmitters.append(membersOf(SchemaObject::Transmitter, &t));
    QJsonArray receivers;
    for (const Receiver &r : s.receivers)
        receivers.append(membersOf(SchemaObject::Receiver, &r));
    QJsonArray targets;
    for (const Target &t : s.targets) {
        QJsonObject o = membersOf(SchemaObject::Target, &t);
        if (t.initialEstimate) // absent: the filter's initial_estimate applies
            o.insert("initial_estimate", toJson(*t.initialEstimate));
        if (!t.manoeuvres.empty()) { // absent: none (files from before manoeuvres read the same)
            QJsonArray manoeuvres;
            for (const Manoeuvre &m : t.manoeuvres) {
                QJsonObject mo = membersOf(SchemaObject::Manoeuvre, &m);
                // Only what it does: a turn, an acceleration, or both (each defaults to 0).
                if (m.turnRateDegPerS == 0.0)
                    mo.remove("turn_rate_deg_per_s");
                if (m.accelMps2 == 0.0)
                    mo.remove("accel_mps2");
                manoeuvres.append(mo);
            }
            o.insert("manoeuvres", manoeuvres);
        }
        targets.append(o);
    }
    QJsonObject measurement = membersOf(SchemaObject::Measurement, &s);
    measurement.insert("kind", latin(nameOf(s.measurement.kind)));
    QJsonObject filter = membersOf(SchemaObject::Filter, &s);
    filter.insert("initial_estimate", toJson(s.filter.initialEstimate));
    QJsonObject policy = membersOf(SchemaObject::Policy, &s);
    policy.insert("solver", latin(nameOf(s.policy.solver)));
    policy.insert("mia_samples",
                  s.policy.miaSamples > 0 ? QJsonValue(s.policy.miaSamples) : QJsonValue(QStringLiteral("auto")));

    QJsonObject document = membersOf(SchemaObject::Document, &s); // name, description
    document.insert("format", latin(kFormat));
    document.insert("version", kVersion);
    document.insert("seed", static_cast<qint64>(s.seed));
    document.insert("time", membersOf(SchemaObject::Time, &s));
    document.insert("environment", membersOf(SchemaObject::Environment, &s));
    document.insert("measurement", measurement);
    document.insert("transmitters", transmitters);
    document.insert("receivers", receivers);
    document.insert("targets", targets);
    if (s.airspace != Airspace{}) // absent: none (files from before airspace read the same)
        document.insert("airspace", airspaceToJson(s.airspace, membersOf(SchemaObject::Airspace, &s)));
    document.insert("filter", filter);
    document.insert("policy", policy);
    document.insert("metrics", membersOf(SchemaObject::Metrics, &s));
    return document;
}

QByteArray serializeScenario(const Scenario &scenario)
{
    std::string out;
    writeValue(out, scenarioToJson(scenario), 0, 0, std::string_view());
    out += "\n";
    return QByteArray::fromStdString(out);
}

} // namespace msts
