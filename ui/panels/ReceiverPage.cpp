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

// The name and the start position.
QGroupBox *identitySection(ScenarioBinder *b, const std::function<Receiver *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection identity(tr("Name and start"), labels);
    auto *name = identity.row(QStringLiteral("receiver.name"), tr("Name"), new QLineEdit, nameTip(tr("receiver")));
    b->bindText(name, tr("name"), member(lookup, &Receiver::name));
    auto *px = identity.row(QStringLiteral("receiver.position_m.x"), tr("Position x"),
                            makeNumber(-kPositionLimitKm, kPositionLimitKm, 3, tr("km")),
                            positionTip(QStringLiteral("x"), QStringLiteral("position_m[0]"),
                                        tr("the receiver's start"), tr("10 km (both UAVs)")));
    b->bindNumber(px, tr("position x"), component(lookup, &Receiver::positionM, 0), 3);
    auto *py = identity.row(QStringLiteral("receiver.position_m.y"), tr("Position y"),
                            makeNumber(-kPositionLimitKm, kPositionLimitKm, 3, tr("km")),
                            positionTip(QStringLiteral("y"), QStringLiteral("position_m[1]"),
                                        tr("the receiver's start"), tr("20 km (UAV 1) and 10 km (UAV 2)")));
    b->bindNumber(py, tr("position y"), component(lookup, &Receiver::positionM, 1), 3);
    return identity.group();
}

// Mobile, the start heading, the speed and the turn limit.
QGroupBox *motionSection(ScenarioBinder *b, const std::function<Receiver *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection motion(tr("Motion"), labels);
    auto *mobile =
        motion.row(QStringLiteral("receiver.mobile"), tr("Mobile"), new QCheckBox(tr("Steered by the policy")),
                   fieldToolTip(tr("Mobile"), QStringLiteral("mobile"),
                                tr("Checked: the UAV flies at its speed and the heading policy steers it "
                                   "each step. Unchecked: a static receiver that stays at its position."),
                                tr("true or false"), tr("true")));
    b->bindBool(mobile, tr("mobile"), member(lookup, &Receiver::mobile));
    auto *heading =
        motion.row(QStringLiteral("receiver.heading_deg"), tr("Heading"), makeNumber(-360.0, 360.0, 2, tr("°"), 5.0),
                   fieldToolTip(tr("Initial heading"), QStringLiteral("heading_deg"),
                                tr("Heading at the start, in degrees counter-clockwise from east (0 = east, "
                                   "90 = north). The policy changes it from step 1."),
                                tr("any angle"), tr("0°")));
    b->bindNumber(heading, tr("heading"), member(lookup, &Receiver::headingDeg));
    auto *speed =
        motion.row(QStringLiteral("receiver.speed_mps"), tr("Speed"), makeNumber(0.0, 1000.0, 3, tr("m/s")),
                   fieldToolTip(tr("Speed"), QStringLiteral("speed_mps"), tr("Constant ground speed V of the UAV."),
                                tr("(0, 1000] m/s when mobile; ≥ 0 when static"), tr("80√2 ≈ 113.137 m/s")));
    b->bindNumber(speed, tr("speed"), member(lookup, &Receiver::speedMps));
    auto *turn = motion.row(QStringLiteral("receiver.max_turn_deg_per_step"), tr("Max turn"),
                            makeNumber(0.0, 180.0, 2, tr("°/step")),
                            fieldToolTip(tr("Turn limit"), QStringLiteral("max_turn_deg_per_step"),
                                         tr("Largest heading change C per time step: the policy chooses within ± this "
                                            "of the previous heading."),
                                         tr("(0, 180] ° per step"), tr("20° per step")));
    b->bindNumber(turn, tr("max turn"), member(lookup, &Receiver::maxTurnDegPerStep));
    return motion.group();
}

// The antenna gain and the noise figure.
QGroupBox *radioSection(ScenarioBinder *b, const std::function<Receiver *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection radio(tr("Radio"), labels);
    auto *gain = radio.row(QStringLiteral("receiver.gain_db"), tr("Antenna gain"), makeNumber(-50.0, 80.0, 2, tr("dB")),
                           fieldToolTip(tr("Antenna gain"), QStringLiteral("gain_db"), tr("Receive antenna gain G_r."),
                                        tr("[-50, 80] dB"), tr("30 dB")));
    b->bindNumber(gain, tr("gain"), member(lookup, &Receiver::gainDb));
    auto *noise = radio.row(
        QStringLiteral("receiver.noise_figure_db"), tr("Noise figure"), makeNumber(0.0, 50.0, 2, tr("dB")),
        fieldToolTip(tr("Noise figure"), QStringLiteral("noise_figure_db"),
                     tr("Receiver noise figure F: the noise power is k T₀ B F."), tr("[0, 50] dB"), tr("5 dB")));
    b->bindNumber(noise, tr("noise figure"), member(lookup, &Receiver::noiseFigureDb));
    return radio.group();
}

} // namespace

QWidget *buildReceiverPage(ScenarioBinder *b, std::function<Receiver *(Scenario &)> lookup)
{
    auto *content = new QWidget;
    QVBoxLayout *layout = pageLayout(content);
    QList<QLabel *> labels;
    layout->addWidget(identitySection(b, lookup, &labels));
    layout->addWidget(motionSection(b, lookup, &labels));
    layout->addWidget(radioSection(b, lookup, &labels));
    layout->addStretch(1);
    alignLabelColumns(labels);
    auto *page = makeScrollPage(content);
    page->setObjectName(QStringLiteral("receiverPage"));
    return page;
}

} // namespace msts::ui::panels
