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

} // namespace

QJsonObject scenarioToJson(const Scenario &s)
{
    QJsonArray transmitters;
    for (const Transmitter &t : s.transmitters)
        transmitters.append(QJsonObject{
            {"name", qs(t.name)},
            {"position_m", toArray(t.positionM)},
            {"velocity_mps", toArray(t.velocityMps)},
            {"avg_power_w", t.avgPowerW},
            {"carrier_hz", t.carrierHz},
            {"gain_db", t.gainDb},
            {"pulses", t.pulses},
            {"ipp_s", t.ippS},
            {"pulse_alpha_per_s", t.pulseAlphaPerS},
            {"losses_db", t.lossesDb},
        });
    QJsonArray receivers;
    for (const Receiver &r : s.receivers)
        receivers.append(QJsonObject{
            {"name", qs(r.name)},
            {"position_m", toArray(r.positionM)},
            {"heading_deg", r.headingDeg},
            {"speed_mps", r.speedMps},
            {"max_turn_deg_per_step", r.maxTurnDegPerStep},
            {"gain_db", r.gainDb},
            {"noise_figure_db", r.noiseFigureDb},
            {"mobile", r.mobile},
        });
    QJsonArray targets;
    for (const Target &t : s.targets) {
        QJsonObject o{
            {"name", qs(t.name)},
            {"position_m", toArray(t.positionM)},
            {"speed_mps", t.speedMps},
            {"heading_deg", t.headingDeg},
            {"rcs_m2", t.rcsM2},
            {"process_noise", toArray(t.processNoise)},
            {"weight", t.weight},
        };
        if (t.initialEstimate) // absent: the filter's initial_estimate applies
            o.insert("initial_estimate", toJson(*t.initialEstimate));
        targets.append(o);
    }
    const auto name = [](std::string_view n) { return QString::fromLatin1(n.data(), static_cast<qsizetype>(n.size())); };
    return QJsonObject{
        {"format", name(kFormat)},
        {"version", kVersion},
        {"name", qs(s.name)},
        {"description", qs(s.description)},
        {"seed", static_cast<qint64>(s.seed)},
        {"time", QJsonObject{{"step_s", s.time.stepS}, {"duration_s", s.time.durationS}}},
        {"environment", QJsonObject{{"noise_temperature_k", s.noiseTemperatureK}}},
        {"measurement", QJsonObject{{"kind", name(nameOf(s.measurement.kind))},
                                    {"noise", s.measurement.noise},
                                    {"floor_delay_s", s.measurement.floorDelayS},
                                    {"floor_doppler_hz", s.measurement.floorDopplerHz}}},
        {"transmitters", transmitters},
        {"receivers", receivers},
        {"targets", targets},
        {"filter", QJsonObject{{"process_noise", toArray(s.filter.processNoise)},
                               {"initial_covariance", toArray(s.filter.initialCovariance)},
                               {"initial_estimate", toJson(s.filter.initialEstimate)}}},
        {"policy", QJsonObject{{"name", qs(s.policy.name)},
                               {"ecm_weights", toArray(s.policy.ecmWeights)},
                               {"solver", name(nameOf(s.policy.solver))},
                               {"grid_points", s.policy.gridPoints},
                               {"mia_samples", s.policy.miaSamples > 0 ? QJsonValue(s.policy.miaSamples)
                                                                       : QJsonValue(QStringLiteral("auto"))},
                               {"standoff_m", s.policy.standoffM},
                               {"horizon_steps", s.policy.horizonSteps}}},
        {"metrics", QJsonObject{{"divergence_m", s.divergenceM}}},
    };
}

QByteArray serializeScenario(const Scenario &scenario)
{
    std::string out;
    writeValue(out, scenarioToJson(scenario), 0, 0, std::string_view());
    out += "\n";
    return QByteArray::fromStdString(out);
}

} // namespace msts
