#pragma once
// Helpers shared by the scenario file tests (tst_scenarioio, tst_scenarioerrors,
// tst_scenariolimits): the example of FORMATS.md and a minimal file, documents edited by key
// path, and the messages of a load.
#include "scenario/ScenarioIo.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <QRegularExpression>
#include <QString>
#include <QStringList>
#include <QtGlobal>

#include <algorithm>
#include <functional>
#include <utility>

namespace msts::test {

inline const char *const kSource = "test.msts.json";

// The example of FORMATS.md, verbatim: the base every malformed document is derived from.
inline const QByteArray kExample = R"({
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

inline const QByteArray kMinimal = R"({
  "format": "msts-scenario",
  "version": 1,
  "transmitters": [ { "name": "Tx", "position_m": [0, 0] } ],
  "receivers": [ { "name": "Rx", "position_m": [1000, 0] } ],
  "targets": [ { "name": "T", "position_m": [0, 30000] } ]
}
)";

// Splits "a.b[1].c" into its first segment and the rest ("a", "b[1].c"; "[1]", "c").
inline std::pair<QString, QString> splitPath(const QString &path)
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
inline QJsonValue edited(const QJsonValue &node, const QString &path, const QJsonValue &value)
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

inline QJsonValue jsonValue(const QString &text)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(("[" + text + "]").toUtf8(), &error);
    if (error.error != QJsonParseError::NoError || doc.array().size() != 1)
        qFatal("test data: not a JSON value: %s", qPrintable(text));
    return doc.array().at(0);
}

// Edits: "path=JSON" sets, "-path" removes.
inline QByteArray editedDocument(const QByteArray &base, const QStringList &edits)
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

inline QString allMessages(const ScenarioLoadResult &r)
{
    QStringList lines;
    for (const ScenarioError &e : r.errors)
        lines << QString::fromStdString(e.message);
    return lines.join(u'\n');
}

inline bool hasError(const ScenarioLoadResult &r, const QString &fragment)
{
    return std::any_of(r.errors.begin(), r.errors.end(),
                       [&](const ScenarioError &e) { return QString::fromStdString(e.message).contains(fragment); });
}

// A JSON array of n objects made by element(i).
inline QString arrayOf(int n, const std::function<QString(int)> &element)
{
    QStringList items;
    for (int i = 0; i < n; ++i)
        items << element(i);
    return "[" + items.join(u',') + "]";
}

inline QString receiversText(int n)
{
    return arrayOf(n, [](int i) {
        return QStringLiteral(R"({"name": "R%1", "position_m": [%2, 0]})").arg(i).arg(1000 * i);
    });
}

} // namespace msts::test
