#include "EntityPages.h"

#include "EntityFields.h"
#include "PanelSupport.h"
#include "PropertyEditor.h"
#include "SchemaFields.h"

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

const scenariofile::FieldSchema &field(std::string_view key) { return panels::field(SchemaObject::Receiver, key); }

// The name and the start position.
QGroupBox *identitySection(ScenarioBinder *b, const std::function<Receiver *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection identity(tr("Name and start"), labels);
    auto *name = identity.row(QStringLiteral("receiver.name"), tr("Name"), new QLineEdit, nameTip(tr("receiver")));
    b->bindText(name, tr("name"), member(lookup, &Receiver::name));
    auto *px = identity.row(QStringLiteral("receiver.position_m.x"), tr("Position x"),
                            makeNumber(field("position_m"), 3, kShownKm),
                            positionTip(QStringLiteral("x"), QStringLiteral("position_m[0]"),
                                        tr("the receiver's start"), tr("10 km (both UAVs)")));
    b->bindNumber(px, tr("position x"), component(lookup, &Receiver::positionM, 0), 3);
    auto *py = identity.row(QStringLiteral("receiver.position_m.y"), tr("Position y"),
                            makeNumber(field("position_m"), 3, kShownKm),
                            positionTip(QStringLiteral("y"), QStringLiteral("position_m[1]"),
                                        tr("the receiver's start"), tr("20 km (UAV 1) and 10 km (UAV 2)")));
    b->bindNumber(py, tr("position y"), component(lookup, &Receiver::positionM, 1), 3);
    return identity.group();
}

// Mobile, the start heading, the speed and the turn limit.
QGroupBox *motionSection(ScenarioBinder *b, const std::function<Receiver *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection motion(tr("Motion"), labels);
    auto *mobile = motion.row(QStringLiteral("receiver.mobile"), tr("Mobile"),
                              new QCheckBox(tr("Steered by the policy")), schemaToolTip(tr("Mobile"), field("mobile")));
    b->bindBool(mobile, tr("mobile"), member(lookup, &Receiver::mobile));
    auto *heading = motion.row(QStringLiteral("receiver.heading_deg"), tr("Heading"),
                               makeNumber(field("heading_deg"), 2, kShownDegrees, 5.0),
                               schemaToolTip(tr("Initial heading"), field("heading_deg"), kShownDegrees,
                                             tr("The policy changes it from step 1.")));
    b->bindNumber(heading, tr("heading"), member(lookup, &Receiver::headingDeg));
    auto *speed =
        motion.row(QStringLiteral("receiver.speed_mps"), tr("Speed"),
                   makeNumber(field("speed_mps"), 3, Shown{tr("m/s")}), schemaToolTip(tr("Speed"), field("speed_mps")));
    b->bindNumber(speed, tr("speed"), member(lookup, &Receiver::speedMps));
    auto *turn = motion.row(QStringLiteral("receiver.max_turn_deg_per_step"), tr("Max turn"),
                            makeNumber(field("max_turn_deg_per_step"), 2, Shown{tr("°/step")}),
                            schemaToolTip(tr("Turn limit"), field("max_turn_deg_per_step"), Shown{tr("° per step")}));
    b->bindNumber(turn, tr("max turn"), member(lookup, &Receiver::maxTurnDegPerStep));
    return motion.group();
}

// The antenna gain and the noise figure.
QGroupBox *radioSection(ScenarioBinder *b, const std::function<Receiver *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection radio(tr("Radio"), labels);
    auto *gain = radio.row(QStringLiteral("receiver.gain_db"), tr("Antenna gain"),
                           makeNumber(field("gain_db"), 2, Shown{tr("dB")}),
                           schemaToolTip(tr("Antenna gain"), field("gain_db"), Shown{tr("dB")}));
    b->bindNumber(gain, tr("gain"), member(lookup, &Receiver::gainDb));
    auto *noise = radio.row(QStringLiteral("receiver.noise_figure_db"), tr("Noise figure"),
                            makeNumber(field("noise_figure_db"), 2, Shown{tr("dB")}),
                            schemaToolTip(tr("Noise figure"), field("noise_figure_db"), Shown{tr("dB")}));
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
