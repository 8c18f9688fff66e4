#include "FormFields.h"

#include <QKeyEvent>
#include <QLineEdit>
#include <QRegularExpression>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace msts::ui::panels {

NumberSpinBox::NumberSpinBox(QWidget *parent)
    : QDoubleSpinBox(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    connect(lineEdit(), &QLineEdit::textEdited, this, &NumberSpinBox::hintWhileTyping);
    // A spin box's policy (Minimum) would keep it at its size hint, as wide as its range's
    // extreme: Preferred lets a narrow dock shrink it to minimumSizeHint.
    setSizePolicy(QSizePolicy::Preferred, sizePolicy().verticalPolicy());
    setAccelerated(true);
}

QString NumberSpinBox::textFromValue(double value) const
{
    QString text = locale().toString(value, 'f', decimals());
    const QString group = locale().groupSeparator();
    if (!group.isEmpty())
        text.remove(group);
    const QString point = locale().decimalPoint();
    if (decimals() > 0 && text.contains(point)) {
        while (text.endsWith(QLatin1Char('0')))
            text.chop(1);
        if (text.endsWith(point))
            text.chop(point.size());
    }
    if (text == QLatin1String("-0"))
        text = QStringLiteral("0");
    return text;
}

QString NumberSpinBox::stripped(const QString &text) const
{
    QString core = text;
    if (!prefix().isEmpty() && core.startsWith(prefix()))
        core.remove(0, prefix().size());
    if (!suffix().isEmpty() && core.endsWith(suffix()))
        core.chop(suffix().size());
    return core.trimmed();
}

double NumberSpinBox::valueFromText(const QString &text) const
{
    const QString core = stripped(text);
    bool ok = false;
    double value = locale().toDouble(core, &ok);
    if (!ok)
        value = QLocale::c().toDouble(core, &ok);
    return ok ? value : QDoubleSpinBox::valueFromText(text);
}

std::optional<double> NumberSpinBox::typedNumber(const QString &text) const
{
    const QString core = stripped(text);
    bool ok = false;
    double value = locale().toDouble(core, &ok);
    if (!ok)
        value = QLocale::c().toDouble(core, &ok);
    if (!ok || !std::isfinite(value))
        return std::nullopt;
    return value;
}

bool NumberSpinBox::outOfRange(const QString &text) const
{
    const std::optional<double> v = typedNumber(text);
    return v && (*v < minimum() || *v > maximum());
}

QString NumberSpinBox::validText() const
{
    if (!m_validText.isEmpty())
        return m_validText;
    return QStringLiteral("[%1, %2]").arg(textFromValue(minimum()), textFromValue(maximum())) +
           (suffix().trimmed().isEmpty() ? QString() : QLatin1Char(' ') + suffix().trimmed());
}

void NumberSpinBox::hintWhileTyping(const QString &text)
{
    if (outOfRange(text)) {
        setStyleSheet(QStringLiteral("QDoubleSpinBox { border: 1px solid #c62828; }"));
        QToolTip::showText(mapToGlobal(QPoint(0, height())), tr("Valid: %1").arg(validText()), this);
    } else if (!styleSheet().isEmpty()) {
        setStyleSheet(QString());
        QToolTip::hideText();
    }
}

void NumberSpinBox::refuseOutOfRange()
{
    const QString typed = lineEdit()->text();
    if (!outOfRange(typed))
        return;
    // Back to the value before the typing began (the digits typed on the way, e.g. 999999999 of
    // 999999999999, were in range and taken as typed): said, not silently.
    if (value() != m_valueBeforeTyping)
        setValue(m_valueBeforeTyping);
    m_rejection = tr("%1 is outside the valid values %2: the value stays %3")
                      .arg(stripped(typed), validText(), textFromValue(value()) + suffix());
    setStyleSheet(QString());
    lineEdit()->setText(textFromValue(value()) + suffix());
    QToolTip::showText(mapToGlobal(QPoint(0, height())), m_rejection, this, QRect(), 6000);
    emit inputRejected(m_rejection);
}

void NumberSpinBox::focusInEvent(QFocusEvent *event)
{
    m_valueBeforeTyping = value();
    QDoubleSpinBox::focusInEvent(event);
}

void NumberSpinBox::focusOutEvent(QFocusEvent *event)
{
    refuseOutOfRange();
    QDoubleSpinBox::focusOutEvent(event);
}

void NumberSpinBox::keyPressEvent(QKeyEvent *event)
{
    const bool enter = event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter;
    if (enter)
        refuseOutOfRange();
    QDoubleSpinBox::keyPressEvent(event);
    if (enter)
        m_valueBeforeTyping = value(); // the next typing starts from here
}

QValidator::State NumberSpinBox::validate(QString &text, int &pos) const
{
    const QValidator::State base = QDoubleSpinBox::validate(text, pos);
    // A number outside the range may be typed (and is said to be outside, then refused):
    // rejecting its keystrokes would cut "999999999999" to the range's digits without a word.
    if (outOfRange(text))
        return QValidator::Intermediate;
    const QString core = stripped(text);
    if (base != QValidator::Invalid || !core.contains(QLatin1Char('e'), Qt::CaseInsensitive))
        return base;
    // Scientific input, e.g. "1e5" or "2.5E-3" (possibly still being typed).
    static const QRegularExpression partial(QStringLiteral("^[+-]?(\\d+([.,]\\d*)?|[.,]\\d+)[eE][+-]?\\d*$"));
    if (!partial.match(core).hasMatch())
        return QValidator::Invalid;
    bool ok = false;
    double value = locale().toDouble(core, &ok);
    if (!ok)
        value = QLocale::c().toDouble(core, &ok);
    return ok && value >= minimum() && value <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
}

QSize NumberSpinBox::minimumSizeHint() const
{
    const QSize hint = QDoubleSpinBox::minimumSizeHint();
    return {std::min(hint.width(), fontMetrics().horizontalAdvance(QLatin1Char('0')) * 10 + 24), hint.height()};
}

void NumberSpinBox::wheelEvent(QWheelEvent *event)
{
    if (!hasFocus()) {
        event->ignore(); // let the scroll area scroll
        return;
    }
    QDoubleSpinBox::wheelEvent(event);
}

IntegerSpinBox::IntegerSpinBox(QWidget *parent) : NumberSpinBox(parent) { setDecimals(0); }

QValidator::State IntegerSpinBox::validate(QString &text, int &pos) const
{
    const QValidator::State state = NumberSpinBox::validate(text, pos);
    // Scientific input ("1.5e0") passes the spin box's own check; a fraction stays unfinished.
    const double typed = valueFromText(text);
    if (state == QValidator::Acceptable && typed != std::round(typed))
        return QValidator::Intermediate;
    return state;
}

ChoiceBox::ChoiceBox(QWidget *parent)
    : QComboBox(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    setMinimumContentsLength(8);
}

void ChoiceBox::wheelEvent(QWheelEvent *event)
{
    if (!hasFocus()) {
        event->ignore();
        return;
    }
    QComboBox::wheelEvent(event);
}

NumberSpinBox *makeNumber(double minimum, double maximum, int decimals, const QString &suffix, double step)
{
    auto *box = new NumberSpinBox;
    box->setDecimals(decimals); // before the range, which is rounded to the decimals
    box->setRange(minimum, maximum);
    box->setSingleStep(step);
    if (!suffix.isEmpty()) // "10 km", but "85°" and "20°/step"
        box->setSuffix(suffix.startsWith(QChar(0x00B0)) ? suffix : QLatin1Char(' ') + suffix);
    return box;
}

IntegerSpinBox *makeInteger(int minimum, int maximum, const QString &suffix)
{
    auto *box = new IntegerSpinBox;
    box->setRange(minimum, maximum);
    box->setSingleStep(1.0);
    if (!suffix.isEmpty())
        box->setSuffix(QLatin1Char(' ') + suffix);
    return box;
}

} // namespace msts::ui::panels
