#include "EntityPages.h"

#include "EntityFields.h"
#include "PanelSupport.h"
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
                            makeNumber(-kPositionLimitKm, kPositionLimitKm, 3, tr("km")),
                            positionTip(QStringLiteral("x"), QStringLiteral("position_m[0]"), tr("the transmitter"),
                                        tr("0 km (the origin)")));
    b->bindNumber(px, tr("position x"), component(lookup, &Transmitter::positionM, 0), 3);
    auto *py = identity.row(QStringLiteral("transmitter.position_m.y"), tr("Position y"),
                            makeNumber(-kPositionLimitKm, kPositionLimitKm, 3, tr("km")),
                            positionTip(QStringLiteral("y"), QStringLiteral("position_m[1]"), tr("the transmitter"),
                                        tr("0 km (the origin)")));
    b->bindNumber(py, tr("position y"), component(lookup, &Transmitter::positionM, 1), 3);
    const QString velocityMeaning =
        tr("Constant velocity of the transmitter, %1 component (east x, north y). 0 and 0: ground based.");
    auto *vx = identity.row(
        QStringLiteral("transmitter.velocity_mps.x"), tr("Velocity x"), makeNumber(-1e4, 1e4, 3, tr("m/s")),
        fieldToolTip(tr("Velocity x"), QStringLiteral("velocity_mps[0]"), velocityMeaning.arg(tr("east")),
                     tr("any finite number"), tr("0 (ground based)")));
    b->bindNumber(vx, tr("velocity x"), component(lookup, &Transmitter::velocityMps, 0));
    auto *vy = identity.row(
        QStringLiteral("transmitter.velocity_mps.y"), tr("Velocity y"), makeNumber(-1e4, 1e4, 3, tr("m/s")),
        fieldToolTip(tr("Velocity y"), QStringLiteral("velocity_mps[1]"), velocityMeaning.arg(tr("north")),
                     tr("any finite number"), tr("0 (ground based)")));
    b->bindNumber(vy, tr("velocity y"), component(lookup, &Transmitter::velocityMps, 1));
    return identity.group();
}

// The radar equation's terms.
QGroupBox *radarSection(ScenarioBinder *b, const std::function<Transmitter *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection radar(tr("Radar"), labels);
    auto *power = radar.row(
        QStringLiteral("transmitter.avg_power_w"), tr("Average power"), makeNumber(0.0, 1e9, 3, tr("W")),
        fieldToolTip(tr("Average power"), QStringLiteral("avg_power_w"),
                     tr("Average transmitted power P_t in the radar equation."), tr("(0, 1e9] W"), tr("15 W")));
    b->bindNumber(power, tr("average power"), member(lookup, &Transmitter::avgPowerW));
    auto *carrier =
        radar.row(QStringLiteral("transmitter.carrier_hz"), tr("Carrier"), makeNumber(0.001, 1000.0, 6, tr("GHz"), 0.1),
                  fieldToolTip(tr("Carrier frequency"), QStringLiteral("carrier_hz"),
                               tr("Carrier frequency f_c, shown in GHz (the file stores Hz). Sets the "
                                  "wavelength and so the Doppler accuracy."),
                               tr("1 MHz to 1 THz (0.001 to 1000 GHz)"), tr("10 GHz")));
    b->bindNumber(carrier, tr("carrier"), member(lookup, &Transmitter::carrierHz), 9);
    auto *gain =
        radar.row(QStringLiteral("transmitter.gain_db"), tr("Antenna gain"), makeNumber(-50.0, 80.0, 2, tr("dB")),
                  fieldToolTip(tr("Antenna gain"), QStringLiteral("gain_db"), tr("Transmit antenna gain G_t."),
                               tr("[-50, 80] dB"), tr("40 dB")));
    b->bindNumber(gain, tr("gain"), member(lookup, &Transmitter::gainDb));
    auto *losses = radar.row(QStringLiteral("transmitter.losses_db"), tr("Losses"), makeNumber(0.0, 100.0, 2, tr("dB")),
                             fieldToolTip(tr("System losses"), QStringLiteral("losses_db"),
                                          tr("Losses L in the radar equation (lower the SNR of every channel of this "
                                             "transmitter)."),
                                          tr("[0, 100] dB"), tr("0 dB")));
    b->bindNumber(losses, tr("losses"), member(lookup, &Transmitter::lossesDb));
    return radar.group();
}

// The pulses integrated per measurement.
QGroupBox *pulsesSection(ScenarioBinder *b, const std::function<Transmitter *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection pulses(tr("Pulses"), labels);
    auto *count = pulses.row(QStringLiteral("transmitter.pulses"), tr("Pulses"), makeInteger(1, 1000000),
                             fieldToolTip(tr("Pulses per measurement"), QStringLiteral("pulses"),
                                          tr("Number of pulses N_p integrated for each measurement."),
                                          tr("an integer in [1, 1 000 000]"), tr("31")));
    b->bindInteger(count, tr("pulses"), member(lookup, &Transmitter::pulses));
    auto *ipp =
        pulses.row(QStringLiteral("transmitter.ipp_s"), tr("Pulse interval"), makeNumber(0.0, 1000.0, 4, tr("ms"), 0.1),
                   fieldToolTip(tr("Inter-pulse period"), QStringLiteral("ipp_s"),
                                tr("Time between pulses T_ipp, shown in ms (the file stores seconds)."),
                                tr("(0, 1000] ms, and α × T_ipp ≥ 10"), tr("1 ms")));
    b->bindNumber(ipp, tr("pulse interval"), member(lookup, &Transmitter::ippS), -3);
    auto *alpha = pulses.row(QStringLiteral("transmitter.pulse_alpha_per_s"), tr("Pulse α"),
                             makeNumber(0.0, 1e12, 2, tr("1/s"), 1000.0),
                             fieldToolTip(tr("Pulse shape α"), QStringLiteral("pulse_alpha_per_s"),
                                          tr("Gaussian pulse parameter α: larger is a shorter pulse, finer delay "
                                             "accuracy. Scientific input works (1e5)."),
                                          tr("> 0 /s, and α × T_ipp ≥ 10"), tr("1e5 /s")));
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
