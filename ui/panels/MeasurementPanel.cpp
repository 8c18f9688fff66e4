#include "MeasurementPanel.h"

#include "PanelSupport.h"
#include "SchemaFields.h"

#include <QCheckBox>
#include <QGroupBox>
#include <QLabel>
#include <QStringList>
#include <QVBoxLayout>

namespace msts::ui::panels {

namespace {

// The floors in the units a radar engineer reads them: a delay is a bistatic range sum
// (c * delay), a Doppler a range-sum rate (lambda * Doppler, per transmitter's carrier).
void addFloorReadouts(FormSection &section, ScenarioBinder *binder)
{
    auto *range = new QLabel;
    auto *rate = new QLabel;
    for (QLabel *label : {range, rate}) {
        label->setWordWrap(true);
        label->setEnabled(false); // the muted colour of derived text
    }
    range->setObjectName(QStringLiteral("measurement.floor_range_readout"));
    rate->setObjectName(QStringLiteral("measurement.floor_rate_readout"));
    // Called after the Doppler floor's row: each readout goes under its field.
    section.form()->insertRow(section.form()->rowCount() - 1, QString(), range);
    section.form()->addRow(QString(), rate);
    binder->onRefresh([range, rate](Scenario &s) {
        range->setText(
            MeasurementPanel::tr("= %1 m of range sum").arg(s.measurement.floorDelayS * kSpeedOfLightMps, 0, 'g', 4));
        QStringList rates;
        for (const Transmitter &t : s.transmitters)
            rates << MeasurementPanel::tr("%1 m/s (%2)")
                         .arg(s.measurement.floorDopplerHz * t.wavelengthM(), 0, 'g', 4)
                         .arg(QString::fromStdString(t.name));
        rate->setText(MeasurementPanel::tr("= range-sum rate %1").arg(rates.join(QStringLiteral(", "))));
    });
}

} // namespace

MeasurementPanel::MeasurementPanel(ScenarioBinder *b, QList<QLabel *> *alignedLabels, QWidget *parent)
    : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(8); // as between the page's other sections
    QList<QLabel *> &labels = *alignedLabels;

    FormSection measurement(tr("Measurements and noise"), &labels);
    auto *kind = measurement.row(QStringLiteral("measurement.kind"), tr("Kind"), new ChoiceBox,
                                 fieldToolTip(tr("Measurement kind"), QStringLiteral("measurement.kind"),
                                              tr("Delay: each channel measures its bistatic delay and Doppler (paper "
                                                 "eq. 1). TDOA: delays relative to the direct path (paper footnote 1, "
                                                 "MODEL.md sec. 4)."),
                                              tr("delay or tdoa"),
                                              paperText(field(SchemaObject::Measurement, "kind"))));
    // The combo box's data: the kind's name in the file.
    const auto key = [](MeasurementKind k) {
        const std::string_view name = scenariofile::nameOf(k);
        return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
    };
    kind->addItem(tr("Delay and Doppler"), key(MeasurementKind::Delay));
    kind->addItem(tr("TDOA and Doppler"), key(MeasurementKind::Tdoa));
    b->bindChoice(
        kind, tr("measurement kind"), [key](Scenario &s) -> QVariant { return key(s.measurement.kind); },
        [](Scenario &s, const QVariant &v) {
            s.measurement.kind =
                scenariofile::measurementKindNamed(v.toString().toStdString()).value_or(MeasurementKind::Delay);
        });
    auto *noise = measurement.row(QStringLiteral("measurement.noise"), tr("Noise"), new QCheckBox(tr("On")),
                                  fieldToolTip(tr("Measurement noise"), QStringLiteral("measurement.noise"),
                                               tr("Unchecked: noise-free measurements, for exact checks and "
                                                  "demonstrations. The filter still uses R."),
                                               tr("true or false"), tr("true")));
    b->bindBool(noise, tr("measurement noise"), [](Scenario &s) { return &s.measurement.noise; });
    auto *floorDelay = measurement.row(
        QStringLiteral("measurement.floor_delay_s"), tr("Delay floor"),
        makeNumber(field(SchemaObject::Measurement, "floor_delay_s"), 4, Shown{tr("ns"), -9, 1e9}, 0.1),
        fieldToolTip(tr("Delay accuracy floor"), QStringLiteral("measurement.floor_delay_s"),
                     tr("Smallest delay standard deviation, whatever the SNR. Shown in "
                        "ns (the file stores seconds)."),
                     validText(field(SchemaObject::Measurement, "floor_delay_s"), Shown{tr("ns"), -9, 1e9}),
                     paperText(field(SchemaObject::Measurement, "floor_delay_s"))));
    b->bindNumber(
        floorDelay, tr("delay floor"), [](Scenario &s) { return &s.measurement.floorDelayS; }, -9);
    auto *floorDoppler = measurement.row(
        QStringLiteral("measurement.floor_doppler_hz"), tr("Doppler floor"),
        makeNumber(field(SchemaObject::Measurement, "floor_doppler_hz"), 4, Shown{tr("Hz"), 0, 1e6}, 0.1),
        fieldToolTip(tr("Doppler accuracy floor"), QStringLiteral("measurement.floor_doppler_hz"),
                     tr("Smallest Doppler standard deviation, whatever the SNR."),
                     validText(field(SchemaObject::Measurement, "floor_doppler_hz"), Shown{tr("Hz"), 0, 1e6}),
                     paperText(field(SchemaObject::Measurement, "floor_doppler_hz"))));
    b->bindNumber(floorDoppler, tr("Doppler floor"), [](Scenario &s) { return &s.measurement.floorDopplerHz; });
    addFloorReadouts(measurement, b);
    auto *temperature = measurement.row(
        QStringLiteral("environment.noise_temperature_k"), tr("Noise temp."),
        makeNumber(field(SchemaObject::Environment, "noise_temperature_k"), 2, Shown{tr("K"), 0, 1e4}, 10.0),
        fieldToolTip(tr("Noise temperature"), QStringLiteral("environment.noise_temperature_k"),
                     tr("Reference temperature T₀ of the receivers' thermal noise "
                        "k T₀ B F."),
                     validText(field(SchemaObject::Environment, "noise_temperature_k"), Shown{tr("K"), 0, 1e4}),
                     paperText(field(SchemaObject::Environment, "noise_temperature_k"))));
    b->bindNumber(temperature, tr("noise temperature"), [](Scenario &s) { return &s.noiseTemperatureK; });
    layout->addWidget(measurement.group());
}

} // namespace msts::ui::panels
