#include "PanelSupport.h"

#include "scenario/ScenarioIo.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QRegularExpression>
#include <QScopedValueRollback>
#include <QScrollArea>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace msts::ui::panels {

namespace {

const char *const kRefusedProperty = "mstsRefused";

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

QString withoutSource(const std::string &message)
{
    // validateScenario's messages name the document "scenario" (and sometimes a line): drop that.
    static const QRegularExpression source(QStringLiteral("^scenario(:\\d+)*: "));
    return QString::fromStdString(message).remove(source);
}

} // namespace

// ---------------------------------------------------------------------------------------------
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

// ---------------------------------------------------------------------------------------------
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
    const std::vector<ScenarioError> after = validateScenario(edited);
    if (after.empty())
        return {};
    // Errors the document already had (say, from a file edited elsewhere) must not block edits
    // of other fields: refuse only what this edit adds.
    const std::vector<ScenarioError> before = validateScenario(current);
    QStringList added;
    for (const ScenarioError &e : after) {
        const bool known =
            std::any_of(before.begin(), before.end(), [&e](const ScenarioError &b) { return b.message == e.message; });
        if (!known)
            added << withoutSource(e.message);
    }
    return added;
}

// ---------------------------------------------------------------------------------------------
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

void ScenarioBinder::bindInteger(QSpinBox *box, const QString &label, std::function<int *(Scenario &)> field)
{
    m_loaders.push_back([box, field](Scenario &s, bool) {
        if (const int *p = field(s); p && box->value() != *p)
            box->setValue(*p);
    });
    connect(box, &QSpinBox::valueChanged, this, [this, box, label, field](int value) {
        if (m_refreshing)
            return;
        Scenario s = scenarioCopy();
        if (int *p = field(s)) {
            *p = value;
            commit(s, label, box);
        }
    });
    connect(box, &QAbstractSpinBox::editingFinished, this, [this] { m_document->finishEditBurst(); });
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
    if (serializeScenario(edited) == serializeScenario(current)) {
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

// ---------------------------------------------------------------------------------------------
QFormLayout *makeForm(QWidget *parent)
{
    auto *form = new QFormLayout(parent);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setRowWrapPolicy(QFormLayout::DontWrapRows);
    form->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    form->setFormAlignment(Qt::AlignLeft | Qt::AlignTop);
    return form;
}

QLabel *addRow(QFormLayout *form, const QString &label, QWidget *field, const QString &toolTip)
{
    auto *l = new QLabel(label);
    l->setBuddy(field);
    l->setToolTip(toolTip);
    field->setToolTip(toolTip);
    form->addRow(l, field);
    return l;
}

void alignLabelColumns(const QList<QLabel *> &labels)
{
    int width = 0;
    for (const QLabel *l : labels)
        width = std::max(width, l->sizeHint().width());
    for (QLabel *l : labels)
        l->setMinimumWidth(width);
}

FormSection::FormSection(const QString &title, QList<QLabel *> *labels)
    : m_group(new QGroupBox(title))
    , m_form(makeForm(m_group))
    , m_labels(labels)
{
}

QScrollArea *makeScrollPage(QWidget *content)
{
    auto *scroll = new QScrollArea;
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    return scroll;
}

QString fieldToolTip(const QString &title, const QString &key, const QString &meaning, const QString &range,
                     const QString &paper)
{
    QString tip = QStringLiteral("<p><b>%1</b> &nbsp;<code>%2</code></p><p>%3</p>").arg(title, key, meaning);
    if (!range.isEmpty())
        tip += QObject::tr("<p>Valid: %1</p>").arg(range);
    if (!paper.isEmpty())
        tip += QObject::tr("<p>Paper: %1</p>").arg(paper);
    return tip;
}

} // namespace msts::ui::panels
