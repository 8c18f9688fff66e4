#include "ValidationMessage.h"
#include "policy/PolicyRegistry.h"

#include "scenario/ScenarioIo.h"

#include <QRegularExpression>

namespace msts::ui::panels {

namespace {

const char *const kRefusedProperty = "mstsRefused";

QString withoutSource(const std::string &message)
{
    // validateScenario's messages name the document "scenario" (and sometimes a line): drop that.
    static const QRegularExpression source(QStringLiteral("^scenario(:\\d+)*: "));
    return QString::fromStdString(message).remove(source);
}

} // namespace

ValidationMessage::ValidationMessage(QWidget *parent)
    : QLabel(parent)
{
    setObjectName(QStringLiteral("validationMessage"));
    setWordWrap(true);
    setTextFormat(Qt::RichText);
    setTextInteractionFlags(Qt::TextSelectableByMouse);
    setFrameShape(QFrame::StyledPanel);
    setMargin(4);
    setAutoFillBackground(true);
    QPalette p = palette();
    p.setColor(QPalette::Window, QColor(0xfd, 0xec, 0xea));
    p.setColor(QPalette::WindowText, QColor(0xa3, 0x12, 0x1f));
    setPalette(p);
    hide();
}

void ValidationMessage::refuse(const QString &fieldLabel, const QStringList &reasons, QWidget *field)
{
    unhighlight();
    m_reasons = reasons;
    QStringList escaped;
    for (const QString &r : reasons)
        escaped << r.toHtmlEscaped();
    QString label = fieldLabel;
    if (!label.isEmpty())
        label[0] = label[0].toUpper();
    setText(tr("<b>%1: not applied</b><br>%2").arg(label.toHtmlEscaped(), escaped.join(QStringLiteral("<br>"))));
    setToolTip(tr("The value was refused and the scenario is unchanged. Correct the value, or select "
                  "another item to discard it."));
    show();
    if (field) {
        m_field = field;
        m_fieldHadOwnPalette = field->testAttribute(Qt::WA_SetPalette);
        m_fieldPalette = field->palette();
        QPalette p = m_fieldPalette;
        p.setColor(QPalette::Base, QColor(0xfb, 0xd5, 0xd5));
        p.setColor(QPalette::Button, QColor(0xf6, 0xc4, 0xc4));
        field->setPalette(p);
        field->setProperty(kRefusedProperty, true);
    }
}

void ValidationMessage::dismiss()
{
    unhighlight();
    m_reasons.clear();
    clear();
    hide();
}

void ValidationMessage::unhighlight()
{
    if (!m_field)
        return;
    m_field->setPalette(m_fieldPalette);
    if (!m_fieldHadOwnPalette)
        m_field->setAttribute(Qt::WA_SetPalette, false);
    m_field->setProperty(kRefusedProperty, false);
    m_field = nullptr;
}

bool isMarkedRefused(const QWidget *field)
{
    return field && field->property(kRefusedProperty).toBool();
}

QStringList newValidationErrors(const Scenario &current, const Scenario &edited)
{
    const std::vector<ScenarioError> after = validateScenario(edited, policyNames());
    if (after.empty())
        return {};
    // Errors the document already had (say, from a file edited elsewhere) must not block edits
    // of other fields: refuse only what this edit adds.
    const std::vector<ScenarioError> before = validateScenario(current, policyNames());
    QStringList added;
    for (const ScenarioError &e : after) {
        const bool known =
            std::any_of(before.begin(), before.end(), [&e](const ScenarioError &b) { return b.message == e.message; });
        if (!known)
            added << withoutSource(e.message);
    }
    return added;
}

} // namespace msts::ui::panels
