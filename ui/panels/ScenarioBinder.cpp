#include "ScenarioBinder.h"

#include "FormFields.h"
#include "ValidationMessage.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QScopedValueRollback>

#include <algorithm>
#include <cmath>

namespace msts::ui::panels {

namespace {

// 10^e, exact for |e| <= 22.
double powerOfTen(int e)
{
    double p = 1.0;
    for (int i = 0; i < std::abs(e); ++i)
        p *= 10.0;
    return e >= 0 ? p : 1.0 / p;
}

// The value a field showing `shown` (rounded to `decimals`) in units of 10^unitPower stands for:
// n * 10^(unitPower - decimals) with n an integer, computed so that 12.346 km is 12346 m exactly
// and 1.5 ms is the double nearest 0.0015 s (what the file would say).
double fromShown(double shown, int decimals, int unitPower)
{
    const double n = std::round(shown * powerOfTen(decimals));
    if (std::abs(n) > 9007199254740992.0) // beyond 2^53 the integer is not exact: plain scaling
        return shown * powerOfTen(unitPower);
    const int k = unitPower - decimals;
    return k >= 0 ? n * powerOfTen(k) : n / powerOfTen(-k);
}

double toShown(double value, int unitPower)
{
    return unitPower >= 0 ? value / powerOfTen(unitPower) : value * powerOfTen(-unitPower);
}

bool sameShown(const QDoubleSpinBox *box, double shown)
{
    const double q = powerOfTen(box->decimals());
    return std::round(box->value() * q) == std::round(std::clamp(shown, box->minimum(), box->maximum()) * q);
}

} // namespace

ScenarioBinder::ScenarioBinder(ScenarioDocument *document, ValidationMessage *message, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_message(message)
{
}

void ScenarioBinder::bindNumber(NumberSpinBox *box, const QString &label,
                                std::function<std::optional<double>(Scenario &)> get,
                                std::function<void(Scenario &, double)> set, int unitPower)
{
    m_loaders.push_back([box, get, unitPower](Scenario &s, bool) {
        if (const std::optional<double> v = get(s)) {
            const double shown = toShown(*v, unitPower);
            if (!sameShown(box, shown))
                box->setValue(shown);
        }
    });
    connect(box, &QDoubleSpinBox::valueChanged, this, [this, box, label, set, unitPower](double shown) {
        if (m_refreshing)
            return;
        Scenario s = scenarioCopy();
        set(s, fromShown(shown, box->decimals(), unitPower));
        commit(s, label, box);
    });
    connect(box, &QAbstractSpinBox::editingFinished, this, [this] { m_document->finishEditBurst(); });
    connect(box, &NumberSpinBox::inputRejected, this,
            [this, label, box](const QString &message) { m_message->refuse(label, {message}, box); });
}

void ScenarioBinder::bindNumber(NumberSpinBox *box, const QString &label, std::function<double *(Scenario &)> field,
                                int unitPower)
{
    bindNumber(
        box, label,
        [field](Scenario &s) -> std::optional<double> {
            if (const double *p = field(s))
                return *p;
            return std::nullopt;
        },
        [field](Scenario &s, double v) {
            if (double *p = field(s))
                *p = v;
        },
        unitPower);
}

void ScenarioBinder::bindInteger(IntegerSpinBox *box, const QString &label, std::function<int *(Scenario &)> field)
{
    m_loaders.push_back([box, field](Scenario &s, bool) {
        if (const int *p = field(s); p && box->intValue() != *p)
            box->setValue(*p);
    });
    connect(box, &QDoubleSpinBox::valueChanged, this, [this, box, label, field] {
        if (m_refreshing)
            return;
        Scenario s = scenarioCopy();
        if (int *p = field(s)) {
            *p = box->intValue();
            commit(s, label, box);
        }
    });
    connect(box, &QAbstractSpinBox::editingFinished, this, [this] { m_document->finishEditBurst(); });
    connect(box, &NumberSpinBox::inputRejected, this,
            [this, label, box](const QString &message) { m_message->refuse(label, {message}, box); });
}

void ScenarioBinder::bindBool(QCheckBox *box, const QString &label, std::function<std::optional<bool>(Scenario &)> get,
                              std::function<void(Scenario &, bool)> set)
{
    m_loaders.push_back([box, get](Scenario &s, bool) {
        if (const std::optional<bool> v = get(s); v && box->isChecked() != *v)
            box->setChecked(*v);
    });
    connect(box, &QCheckBox::toggled, this, [this, box, label, set](bool checked) {
        if (m_refreshing)
            return;
        Scenario s = scenarioCopy();
        set(s, checked);
        commit(s, label, box, true);
    });
}

void ScenarioBinder::bindBool(QCheckBox *box, const QString &label, std::function<bool *(Scenario &)> field)
{
    bindBool(
        box, label,
        [field](Scenario &s) -> std::optional<bool> {
            if (const bool *p = field(s))
                return *p;
            return std::nullopt;
        },
        [field](Scenario &s, bool v) {
            if (bool *p = field(s))
                *p = v;
        });
}

void ScenarioBinder::bindText(QLineEdit *edit, const QString &label, std::function<std::string *(Scenario &)> field)
{
    m_loaders.push_back([edit, field](Scenario &s, bool subjectChanged) {
        const std::string *p = field(s);
        if (!p)
            return;
        // Do not overwrite what the user is typing because the map moved something meanwhile.
        if (!subjectChanged && edit->hasFocus() && edit->isModified())
            return;
        const QString text = QString::fromStdString(*p);
        if (edit->text() != text)
            edit->setText(text);
    });
    connect(edit, &QLineEdit::editingFinished, this, [this, edit, label, field] {
        if (m_refreshing)
            return;
        Scenario s = scenarioCopy();
        std::string *p = field(s);
        const std::string text = edit->text().toStdString();
        if (!p || *p == text)
            return;
        *p = text;
        if (commit(s, label, edit, true))
            edit->setModified(false);
    });
}

void ScenarioBinder::bindChoice(QComboBox *box, const QString &label, std::function<QVariant(Scenario &)> get,
                                std::function<void(Scenario &, const QVariant &)> set)
{
    m_loaders.push_back([box, get](Scenario &s, bool) {
        const int index = box->findData(get(s));
        if (index >= 0 && index != box->currentIndex())
            box->setCurrentIndex(index);
    });
    connect(box, &QComboBox::currentIndexChanged, this, [this, box, label, set](int index) {
        if (m_refreshing || index < 0)
            return;
        Scenario s = scenarioCopy();
        set(s, box->itemData(index));
        commit(s, label, box, true);
    });
}

void ScenarioBinder::refresh(bool subjectChanged)
{
    const QScopedValueRollback guard(m_refreshing, true);
    m_message->dismiss();
    Scenario s = m_document->scenario();
    for (const auto &load : m_loaders)
        load(s, subjectChanged);
    for (const auto &hook : m_hooks)
        hook(s);
}

bool ScenarioBinder::commit(const Scenario &edited, const QString &label, QWidget *field, bool discrete)
{
    const Scenario &current = m_document->scenario();
    const QStringList errors = newValidationErrors(current, edited);
    if (!errors.isEmpty()) {
        m_message->refuse(label, errors, field);
        return false;
    }
    if (edited == current) {
        m_message->dismiss(); // e.g. a refused value typed back to the document's
        return true;
    }
    const QString subject = m_subject ? m_subject() : QString();
    const QString text = subject.isEmpty() ? tr("Set %1").arg(label) : tr("Set %1 of %2").arg(label, subject);
    m_message->dismiss();
    if (discrete)
        m_document->finishEditBurst();
    m_document->edit(edited, text, ScenarioDocument::PropertyMerge);
    if (discrete)
        m_document->finishEditBurst();
    return true;
}

} // namespace msts::ui::panels
