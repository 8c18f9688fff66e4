#include "MeasurementPanel.h"

#include "PanelSupport.h"

#include <QCheckBox>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

namespace msts::ui::panels {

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
                                              tr("delay or tdoa"), tr("delay")));
    kind->addItem(tr("Delay and Doppler"), QStringLiteral("delay"));
    kind->addItem(tr("TDOA and Doppler"), QStringLiteral("tdoa"));
    b->bindChoice(
        kind, tr("measurement kind"),
        [](Scenario &s) -> QVariant {
            return s.measurement.kind == MeasurementKind::Tdoa ? QStringLiteral("tdoa") : QStringLiteral("delay");
        },
        [](Scenario &s, const QVariant &v) {
            s.measurement.kind = v.toString() == QLatin1String("tdoa") ? MeasurementKind::Tdoa : MeasurementKind::Delay;
        });
    auto *noise = measurement.row(QStringLiteral("measurement.noise"), tr("Noise"), new QCheckBox(tr("On")),
                                  fieldToolTip(tr("Measurement noise"), QStringLiteral("measurement.noise"),
                                               tr("Unchecked: noise-free measurements, for exact checks and "
                                                  "demonstrations. The filter still uses R."),
                                               tr("true or false"), tr("true")));
    b->bindBool(noise, tr("measurement noise"), [](Scenario &s) { return &s.measurement.noise; });
    auto *floorDelay = measurement.row(
        QStringLiteral("measurement.floor_delay_s"), tr("Delay floor"), makeNumber(0.0, 1e9, 4, tr("ns"), 0.1),
        fieldToolTip(tr("Delay accuracy floor"), QStringLiteral("measurement.floor_delay_s"),
                     tr("Smallest delay standard deviation, whatever the SNR. Shown in "
                        "ns (the file stores seconds)."),
                     tr("≥ 0 ns"), tr("0 (none)")));
    b->bindNumber(
        floorDelay, tr("delay floor"), [](Scenario &s) { return &s.measurement.floorDelayS; }, -9);
    auto *floorDoppler = measurement.row(
        QStringLiteral("measurement.floor_doppler_hz"), tr("Doppler floor"), makeNumber(0.0, 1e6, 4, tr("Hz"), 0.1),
        fieldToolTip(tr("Doppler accuracy floor"), QStringLiteral("measurement.floor_doppler_hz"),
                     tr("Smallest Doppler standard deviation, whatever the SNR."), tr("≥ 0 Hz"), tr("0 (none)")));
    b->bindNumber(floorDoppler, tr("Doppler floor"), [](Scenario &s) { return &s.measurement.floorDopplerHz; });
    auto *temperature = measurement.row(
        QStringLiteral("environment.noise_temperature_k"), tr("Noise temp."), makeNumber(0.0, 1e4, 2, tr("K"), 10.0),
        fieldToolTip(tr("Noise temperature"), QStringLiteral("environment.noise_temperature_k"),
                     tr("Reference temperature T₀ of the receivers' thermal noise "
                        "k T₀ B F."),
                     tr("(0, 10 000] K"), tr("290 K")));
    b->bindNumber(temperature, tr("noise temperature"), [](Scenario &s) { return &s.noiseTemperatureK; });
    layout->addWidget(measurement.group());
}

} // namespace msts::ui::panels
