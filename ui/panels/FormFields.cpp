#include "FormFields.h"

#include <QRegularExpression>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace msts::ui::panels {

NumberSpinBox::NumberSpinBox(QWidget *parent)
    : QDoubleSpinBox(parent)
{
    setFocusPolicy(Qt::StrongFocus);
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

QValidator::State NumberSpinBox::validate(QString &text, int &pos) const
{
    const QValidator::State base = QDoubleSpinBox::validate(text, pos);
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

IntegerSpinBox::IntegerSpinBox(QWidget *parent)
    : QSpinBox(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setAccelerated(true);
}

void IntegerSpinBox::wheelEvent(QWheelEvent *event)
{
    if (!hasFocus()) {
        event->ignore();
        return;
    }
    QSpinBox::wheelEvent(event);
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
    if (!suffix.isEmpty())
        box->setSuffix(QLatin1Char(' ') + suffix);
    return box;
}

} // namespace msts::ui::panels
