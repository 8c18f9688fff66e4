#include "SchemaFields.h"

#include "FormLayout.h"

#include <QLocale>

#include <cmath>

namespace msts::ui::panels {
namespace {

using scenariofile::FieldSchema;
using scenariofile::SchemaObject;

QString text(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

double shownValue(double fileValue, const Shown &shown) { return fileValue / std::pow(10.0, shown.exponent); }

QString number(double v)
{
    QString s = QString::number(v, 'g', 12);
    if (std::abs(v) >= 10000.0 && std::abs(v) < 1e9 && v == std::trunc(v)) // 10 000, as the panels write it
        s = QLocale(QLocale::English).toString(static_cast<qlonglong>(v)).replace(QLatin1Char(','), QChar(0x2009));
    return s;
}

// The key as the tooltip shows it: a list element's own key, a section's with its section.
QString keyText(const FieldSchema &f)
{
    switch (f.object) {
    case SchemaObject::Document:
    case SchemaObject::Transmitter:
    case SchemaObject::Receiver:
    case SchemaObject::Target: return text(f.key);
    default: return text(scenariofile::objectKey(f.object)) + QLatin1Char('.') + text(f.key);
    }
}

} // namespace

NumberSpinBox *makeNumber(const FieldSchema &field, int decimals, const Shown &shown, double step)
{
    const double lo = std::isfinite(field.range.lo) ? shownValue(field.range.lo, shown) : -shown.limit;
    const double hi = std::isfinite(field.range.hi) ? shownValue(field.range.hi, shown) : shown.limit;
    NumberSpinBox *box = makeNumber(lo, hi, decimals, shown.unit, step);
    box->setValidText(validText(field, shown));
    return box;
}

IntegerSpinBox *makeInteger(const FieldSchema &field, const QString &suffix)
{
    const auto bound = [](double v, int otherwise) {
        return std::isfinite(v) ? static_cast<int>(v) : otherwise;
    };
    return makeInteger(bound(field.range.lo, 0), bound(field.range.hi, 1000000), suffix);
}

QString validText(const FieldSchema &field, const Shown &shown)
{
    const QString range = rangeText(field, shown);
    return field.rule.empty() ? range : range + QLatin1Char(' ') + text(field.rule);
}

QString rangeText(const FieldSchema &field, const Shown &shown)
{
    const scenariofile::Range &r = field.range;
    const QString unit = shown.unit.isEmpty() || shown.unit.startsWith(QChar(0x00B0)) ? shown.unit
                                                                                      : QLatin1Char(' ') + shown.unit;
    const bool hasLo = std::isfinite(r.lo), hasHi = std::isfinite(r.hi);
    const QString integer = field.type == scenariofile::FieldType::Integer ? QObject::tr("an integer in ") : QString();
    if (hasLo && hasHi)
        return integer + (r.loOpen ? QLatin1Char('(') : QLatin1Char('[')) + number(shownValue(r.lo, shown)) +
               QStringLiteral(", ") + number(shownValue(r.hi, shown)) + (r.hiOpen ? QLatin1Char(')') : QLatin1Char(']')) +
               unit;
    if (hasLo)
        return (r.loOpen ? QStringLiteral("> ") : QStringLiteral("≥ ")) + number(shownValue(r.lo, shown)) + unit;
    if (hasHi)
        return (r.hiOpen ? QStringLiteral("< ") : QStringLiteral("≤ ")) + number(shownValue(r.hi, shown)) + unit;
    return QObject::tr("any number");
}

QString paperText(const FieldSchema &field) { return text(field.paper); }

QString estimateChoiceKey(InitialEstimateKind kind)
{
    switch (kind) {
    case InitialEstimateKind::Truth:
        return text(scenariofile::kInitialEstimateWords[0]);
    case InitialEstimateKind::Perturbed:
        return text(scenariofile::kInitialEstimateWords[1]);
    case InitialEstimateKind::Explicit:
        break;
    }
    return QStringLiteral("explicit");
}

InitialEstimateKind estimateKindOfChoice(const QString &key)
{
    if (key == estimateChoiceKey(InitialEstimateKind::Truth))
        return InitialEstimateKind::Truth;
    if (key == estimateChoiceKey(InitialEstimateKind::Perturbed))
        return InitialEstimateKind::Perturbed;
    return InitialEstimateKind::Explicit;
}

QString schemaToolTip(const QString &title, const FieldSchema &field, const Shown &shown, const QString &note)
{
    QString meaning = text(field.description);
    if (!note.isEmpty())
        meaning += QLatin1Char(' ') + note;
    return fieldToolTip(title, keyText(field), meaning, validText(field, shown), paperText(field));
}

} // namespace msts::ui::panels
