#pragma once
// Panel rows from the scenario schema (core/scenario/ScenarioSchema): a field's spin box takes
// its range from the schema, and its tooltip the schema's description, valid values and paper
// value, so that no range of the file format is written twice.
#include "FormFields.h"

#include "scenario/ScenarioSchema.h"

#include <QString>

namespace msts::ui::panels {

// How a field is shown: its value / 10^exponent, with the unit as suffix (km for metres: 3).
struct Shown {
    QString unit;          // the suffix; "" for none
    int exponent = 0;      // shown value = file value / 10^exponent
    double limit = 1e12;   // the spin box's bound where the schema sets none, in the shown unit
};

using scenariofile::SchemaObject;

// Positions in km, headings in degrees (the file's units are metres and degrees).
inline const Shown kShownKm{QStringLiteral("km"), 3, 1e4};
inline const Shown kShownDegrees{QStringLiteral("°"), 0, 360.0};

inline const scenariofile::FieldSchema &field(SchemaObject object, std::string_view key)
{
    return scenariofile::schemaField(object, key);
}

// The "Start from" choice's item for an initial estimate: the file's word ("truth", "perturbed"
// from the schema's kInitialEstimateWords) or "explicit"; and back.
QString estimateChoiceKey(InitialEstimateKind kind);
InitialEstimateKind estimateKindOfChoice(const QString &key);

// The paper's value, as the schema writes it ("" when the paper sets none).
QString paperText(const scenariofile::FieldSchema &field);

NumberSpinBox *makeNumber(const scenariofile::FieldSchema &field, int decimals, const Shown &shown, double step = 1.0);
IntegerSpinBox *makeInteger(const scenariofile::FieldSchema &field, const QString &suffix = {});

// The range in the shown unit: "[-50, 80] dB", "> 0 km", "any number".
QString rangeText(const scenariofile::FieldSchema &field, const Shown &shown = {});
// The valid values: the range, then the schema's rule where one depends on other fields.
QString validText(const scenariofile::FieldSchema &field, const Shown &shown = {});

// A row's tooltip: the title, the key, the schema's description (then note, e.g. the unit the
// panel shows), the valid values and the paper's value.
QString schemaToolTip(const QString &title, const scenariofile::FieldSchema &field, const Shown &shown = {},
                      const QString &note = {});

} // namespace msts::ui::panels
