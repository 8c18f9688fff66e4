#pragma once
// The side panels' input fields: numbers that show their unit and accept scientific input, and
// choices, all of which may be narrower than their content and ignore the mouse wheel unless
// they have focus.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QString>

#include <cmath>
#include <optional>

class QWheelEvent;

namespace msts::ui::panels {

// A QDoubleSpinBox that shows no trailing zeros ("10 GHz", not "10.000000 GHz"), accepts
// scientific input ("1e5"), and ignores the mouse wheel unless it has focus (so scrolling a panel
// never edits a value by accident).
class NumberSpinBox : public QDoubleSpinBox {
    Q_OBJECT

public:
    explicit NumberSpinBox(QWidget *parent = nullptr);

    QString textFromValue(double value) const override;
    double valueFromText(const QString &text) const override;
    QValidator::State validate(QString &text, int &pos) const override;
    // Not as wide as the range's extreme ("1000000000000 m²/s²"): the docks are narrow and the
    // usual values are short. The layout still gives the field all the width there is.
    QSize minimumSizeHint() const override;

    // The valid values in words ("(0, 1000] m/s"), said beside the field while the user types a
    // number outside them, and when such a number is left: the field then keeps its value and
    // says so (inputRejected), never cutting or dropping the input silently. Default: the range.
    void setValidText(const QString &text) { m_validText = text; }
    QString validText() const;
    // The last refusal's words; empty until one.
    QString rejection() const { return m_rejection; }

signals:
    void inputRejected(const QString &message);

protected:
    void wheelEvent(QWheelEvent *event) override;
    void focusInEvent(QFocusEvent *event) override;
    void focusOutEvent(QFocusEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    QString stripped(const QString &text) const;
    // The number the text says, when it says one (in the locale's or the C form).
    std::optional<double> typedNumber(const QString &text) const;
    bool outOfRange(const QString &text) const;
    void hintWhileTyping(const QString &text);
    // When the text is a number outside the range: says so and leaves the value as it was.
    void refuseOutOfRange();

    QString m_validText;
    double m_valueBeforeTyping = 0.0;
    QString m_rejection;
};

// A whole-number field with NumberSpinBox's ways: a number outside the range may be typed, is
// marked, and is refused in words. A fraction is refused too (never rounded silently).
class IntegerSpinBox : public NumberSpinBox {
    Q_OBJECT

public:
    explicit IntegerSpinBox(QWidget *parent = nullptr);

    int intValue() const { return static_cast<int>(std::lround(value())); }
    QValidator::State validate(QString &text, int &pos) const override;
};

// A QComboBox that may shrink below its longest item (the panels are narrow docks) and ignores
// the mouse wheel unless it has focus.
class ChoiceBox : public QComboBox {
    Q_OBJECT

public:
    explicit ChoiceBox(QWidget *parent = nullptr);

protected:
    void wheelEvent(QWheelEvent *event) override;
};

// A number field with its range, shown decimals and unit suffix ("" for none).
NumberSpinBox *makeNumber(double minimum, double maximum, int decimals, const QString &suffix, double step = 1.0);
IntegerSpinBox *makeInteger(int minimum, int maximum, const QString &suffix = {});

} // namespace msts::ui::panels
