#include "EntityPages.h"

#include "EntityFields.h"
#include "PanelSupport.h"
#include "SchemaFields.h"
#include "PropertyEditor.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QVBoxLayout>

namespace msts::ui::panels {
namespace {

// The page's texts are the property editor's.
QString tr(const char *text) { return PropertyEditor::tr(text); }

// The name, position and velocity.
QGroupBox *identitySection(ScenarioBinder *b, const std::function<Transmitter *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection identity(tr("Name and motion"), labels);
    auto *name =
        identity.row(QStringLiteral("transmitter.name"), tr("Name"), new QLineEdit, nameTip(tr("transmitter")));
    b->bindText(name, tr("name"), member(lookup, &Transmitter::name));
    auto *px = identity.row(QStringLiteral("transmitter.position_m.x"), tr("Position x"),
                            makeNumber(field(SchemaObject::Transmitter, "position_m"), 3, Shown{tr("km"), 3, 1e4}),
                            positionTip(QStringLiteral("x"), QStringLiteral("position_m[0]"), tr("the transmitter"),
                                        tr("0 km (the origin)")));
    b->bindNumber(px, tr("position x"), component(lookup, &Transmitter::positionM, 0), 3);
    auto *py = identity.row(QStringLiteral("transmitter.position_m.y"), tr("Position y"),
                            makeNumber(field(SchemaObject::Transmitter, "position_m"), 3, Shown{tr("km"), 3, 1e4}),
                            positionTip(QStringLiteral("y"), QStringLiteral("position_m[1]"), tr("the transmitter"),
                                        tr("0 km (the origin)")));
    b->bindNumber(py, tr("position y"), component(lookup, &Transmitter::positionM, 1), 3);
    const QString velocityMeaning =
        tr("Constant velocity of the transmitter, %1 component (east x, north y). 0 and 0: ground based.");
    auto *vx =
        identity.row(QStringLiteral("transmitter.velocity_mps.x"), tr("Velocity x"),
                     makeNumber(field(SchemaObject::Transmitter, "velocity_mps"), 3, Shown{tr("m/s"), 0, 1e4}),
                     fieldToolTip(tr("Velocity x"), QStringLiteral("velocity_mps[0]"), velocityMeaning.arg(tr("east")),
                                  validText(field(SchemaObject::Transmitter, "velocity_mps"), Shown{tr("m/s"), 0, 1e4}),
                                  paperText(field(SchemaObject::Transmitter, "velocity_mps"))));
    b->bindNumber(vx, tr("velocity x"), component(lookup, &Transmitter::velocityMps, 0));
    auto *vy =
        identity.row(QStringLiteral("transmitter.velocity_mps.y"), tr("Velocity y"),
                     makeNumber(field(SchemaObject::Transmitter, "velocity_mps"), 3, Shown{tr("m/s"), 0, 1e4}),
                     fieldToolTip(tr("Velocity y"), QStringLiteral("velocity_mps[1]"), velocityMeaning.arg(tr("north")),
                                  validText(field(SchemaObject::Transmitter, "velocity_mps"), Shown{tr("m/s"), 0, 1e4}),
                                  paperText(field(SchemaObject::Transmitter, "velocity_mps"))));
    b->bindNumber(vy, tr("velocity y"), component(lookup, &Transmitter::velocityMps, 1));
    return identity.group();
}

// The radar equation's terms.
QGroupBox *radarSection(ScenarioBinder *b, const std::function<Transmitter *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection radar(tr("Radar"), labels);
    auto *power =
        radar.row(QStringLiteral("transmitter.avg_power_w"), tr("Average power"),
                  makeNumber(field(SchemaObject::Transmitter, "avg_power_w"), 3, Shown{tr("W"), 0, 1e9}),
                  fieldToolTip(tr("Average power"), QStringLiteral("avg_power_w"),
                               tr("Average transmitted power P_t in the radar equation."),
                               validText(field(SchemaObject::Transmitter, "avg_power_w"), Shown{tr("W"), 0, 1e9}),
                               paperText(field(SchemaObject::Transmitter, "avg_power_w"))));
    b->bindNumber(power, tr("average power"), member(lookup, &Transmitter::avgPowerW));
    auto *carrier =
        radar.row(QStringLiteral("transmitter.carrier_hz"), tr("Carrier"),
                  makeNumber(field(SchemaObject::Transmitter, "carrier_hz"), 6, Shown{tr("GHz"), 9, 1000.0}, 0.1),
                  fieldToolTip(tr("Carrier frequency"), QStringLiteral("carrier_hz"),
                               tr("Carrier frequency f_c, shown in GHz (the file stores Hz). Sets the "
                                  "wavelength and so the Doppler accuracy."),
                               validText(field(SchemaObject::Transmitter, "carrier_hz"), Shown{tr("GHz"), 9, 1000.0}),
                               paperText(field(SchemaObject::Transmitter, "carrier_hz"))));
    b->bindNumber(carrier, tr("carrier"), member(lookup, &Transmitter::carrierHz), 9);
    auto *gain =
        radar.row(QStringLiteral("transmitter.gain_db"), tr("Antenna gain"),
                  makeNumber(field(SchemaObject::Transmitter, "gain_db"), 2, Shown{tr("dB"), 0, 80.0}),
                  fieldToolTip(tr("Antenna gain"), QStringLiteral("gain_db"), tr("Transmit antenna gain G_t."),
                               validText(field(SchemaObject::Transmitter, "gain_db"), Shown{tr("dB"), 0, 80.0}),
                               paperText(field(SchemaObject::Transmitter, "gain_db"))));
    b->bindNumber(gain, tr("gain"), member(lookup, &Transmitter::gainDb));
    auto *losses =
        radar.row(QStringLiteral("transmitter.losses_db"), tr("Losses"),
                  makeNumber(field(SchemaObject::Transmitter, "losses_db"), 2, Shown{tr("dB"), 0, 100.0}),
                  fieldToolTip(tr("System losses"), QStringLiteral("losses_db"),
                               tr("Losses L in the radar equation (lower the SNR of every channel of this "
                                  "transmitter)."),
                               validText(field(SchemaObject::Transmitter, "losses_db"), Shown{tr("dB"), 0, 100.0}),
                               paperText(field(SchemaObject::Transmitter, "losses_db"))));
    b->bindNumber(losses, tr("losses"), member(lookup, &Transmitter::lossesDb));
    return radar.group();
}

// The pulses integrated per measurement.
QGroupBox *pulsesSection(ScenarioBinder *b, const std::function<Transmitter *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection pulses(tr("Pulses"), labels);
    auto *count = pulses.row(QStringLiteral("transmitter.pulses"), tr("Pulses"),
                             makeInteger(field(SchemaObject::Transmitter, "pulses")),
                             fieldToolTip(tr("Pulses per measurement"), QStringLiteral("pulses"),
                                          tr("Number of pulses N_p integrated for each measurement."),
                                          validText(field(SchemaObject::Transmitter, "pulses"), Shown{}),
                                          paperText(field(SchemaObject::Transmitter, "pulses"))));
    b->bindInteger(count, tr("pulses"), member(lookup, &Transmitter::pulses));
    auto *ipp =
        pulses.row(QStringLiteral("transmitter.ipp_s"), tr("Pulse interval"),
                   makeNumber(field(SchemaObject::Transmitter, "ipp_s"), 4, Shown{tr("ms"), -3, 1000.0}, 0.1),
                   fieldToolTip(tr("Inter-pulse period"), QStringLiteral("ipp_s"),
                                tr("Time between pulses T_ipp, shown in ms (the file stores seconds)."),
                                validText(field(SchemaObject::Transmitter, "ipp_s"), Shown{tr("ms"), -3, 1000.0}),
                                paperText(field(SchemaObject::Transmitter, "ipp_s"))));
    b->bindNumber(ipp, tr("pulse interval"), member(lookup, &Transmitter::ippS), -3);
    auto *alpha = pulses.row(
        QStringLiteral("transmitter.pulse_alpha_per_s"), tr("Pulse α"),
        makeNumber(field(SchemaObject::Transmitter, "pulse_alpha_per_s"), 2, Shown{tr("1/s"), 0, 1e12}, 1000.0),
        fieldToolTip(tr("Pulse shape α"), QStringLiteral("pulse_alpha_per_s"),
                     tr("Gaussian pulse parameter α: larger is a shorter pulse, finer delay "
                        "accuracy. Scientific input works (1e5)."),
                     validText(field(SchemaObject::Transmitter, "pulse_alpha_per_s"), Shown{tr("1/s"), 0, 1e12}),
                     paperText(field(SchemaObject::Transmitter, "pulse_alpha_per_s"))));
    b->bindNumber(alpha, tr("pulse alpha"), member(lookup, &Transmitter::pulseAlphaPerS));
    auto *product = pulses.row(QStringLiteral("transmitter.alpha_times_ipp"), tr("α × interval"), new QLabel,
                               fieldToolTip(tr("α × T_ipp"), QStringLiteral("pulse_alpha_per_s * ipp_s"),
                                            tr("The pulse must be short against its interval: the validator requires "
                                               "α × T_ipp ≥ 10."),
                                            tr("≥ 10"), tr("100")));
    b->onRefresh([lookup, product](Scenario &s) {
        if (const Transmitter *t = lookup(s)) {
            const double v = t->pulseAlphaPerS * t->ippS;
            product->setText(tr("%1 (needs ≥ 10)").arg(QLocale().toString(v, 'g', 6)));
        }
    });
    return pulses.group();
}

} // namespace

QWidget *buildTransmitterPage(ScenarioBinder *b, std::function<Transmitter *(Scenario &)> lookup)
{
    auto *content = new QWidget;
    QVBoxLayout *layout = pageLayout(content);
    QList<QLabel *> labels;
    layout->addWidget(identitySection(b, lookup, &labels));
    layout->addWidget(radarSection(b, lookup, &labels));
    layout->addWidget(pulsesSection(b, lookup, &labels));
    layout->addStretch(1);
    alignLabelColumns(labels);
    auto *page = makeScrollPage(content);
    page->setObjectName(QStringLiteral("transmitterPage"));
    return page;
}

} // namespace msts::ui::panels
