// The panels' number fields take their ranges and tooltips from the scenario schema
// (ui/panels/SchemaFields): every spin box named after a schema field has the schema's bounds in
// the unit its suffix shows, and its tooltip gives the schema's paper value.
#include "ScenarioDocument.h"
#include "TestSupport.h"
#include "panels/PolicyPanel.h"
#include "panels/PropertyEditor.h"
#include "panels/SchemaFields.h"
#include "scenario/ScenarioSchema.h"

#include <QAbstractSpinBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <memory>
#include <optional>

using namespace msts;
using namespace msts::ui;
using scenariofile::FieldSchema;
using scenariofile::SchemaObject;

namespace {

// "receiver.gain_db" -> the receivers' gain_db; "policy.grid_points" -> policy.grid_points;
// "transmitter.position_m.x" -> position_m. Other names (rows that are not fields): none.
const FieldSchema *fieldNamed(const QString &name)
{
    const QStringList parts = name.split(QLatin1Char('.'));
    if (parts.size() < 2)
        return nullptr;
    static const QHash<QString, SchemaObject> objects{
        {QStringLiteral("transmitter"), SchemaObject::Transmitter}, {QStringLiteral("receiver"), SchemaObject::Receiver},
        {QStringLiteral("target"), SchemaObject::Target},           {QStringLiteral("time"), SchemaObject::Time},
        {QStringLiteral("environment"), SchemaObject::Environment}, {QStringLiteral("measurement"), SchemaObject::Measurement},
        {QStringLiteral("filter"), SchemaObject::Filter},           {QStringLiteral("policy"), SchemaObject::Policy},
        {QStringLiteral("metrics"), SchemaObject::Metrics}};
    if (!objects.contains(parts[0]))
        return nullptr;
    for (const FieldSchema &f : scenariofile::scenarioSchema())
        if (f.object == objects[parts[0]] && QString::fromLatin1(f.key.data(), qsizetype(f.key.size())) == parts[1])
            return &f;
    return nullptr;
}

// The power of ten a suffix shows the file's unit in (km for metres: 3), written here once more,
// independently of the panels.
std::optional<int> exponentOf(const QString &suffix, const FieldSchema &f)
{
    const QString s = suffix.trimmed();
    if (s == QStringLiteral("km"))
        return 3;
    if (s == QStringLiteral("GHz"))
        return 9;
    if (s == QStringLiteral("ms"))
        return -3;
    if (s == QStringLiteral("ns"))
        return -9;
    if (s.isEmpty() || s == QString::fromLatin1(f.unit.data(), qsizetype(f.unit.size())) || s.startsWith(QChar(0x00B0)) ||
        s == QStringLiteral("m²") || s == QStringLiteral("per UAV") || s.contains(QStringLiteral("m²/s")))
        return 0;
    return std::nullopt;
}

} // namespace

class TestUiSchemaFields : public QObject {
    Q_OBJECT
private slots:
    void boundsAndTooltipsAreTheSchemas();
    void outOfRangeInputIsSaidAndRefused();
    void outOfRangeIntegerIsSaidAndRefused();
};

void TestUiSchemaFields::boundsAndTooltipsAreTheSchemas()
{
    ScenarioDocument document;
    document.reset(test::paperScenario());
    PropertyEditor editor(&document);
    PolicyPanel policy(&document);
    int checked = 0;
    for (QWidget *root : {static_cast<QWidget *>(&editor), static_cast<QWidget *>(&policy)}) {
        for (QAbstractSpinBox *box : root->findChildren<QAbstractSpinBox *>()) {
            const FieldSchema *f = fieldNamed(box->objectName());
            if (!f || f->key == "mia_samples" || f->key == "initial_estimate")
                continue; // MIA's least count depends on M; an estimate's velocity is unbounded
            double lo = 0, hi = 0;
            QString suffix;
            if (auto *d = qobject_cast<QDoubleSpinBox *>(box)) // integer fields too
                lo = d->minimum(), hi = d->maximum(), suffix = d->suffix();
            const std::optional<int> exponent = exponentOf(suffix, *f);
            QVERIFY2(exponent, qPrintable(box->objectName() + ": unexpected suffix " + suffix));
            const double scale = std::pow(10.0, *exponent);
            if (std::isfinite(f->range.lo))
                QVERIFY2(std::abs(lo - f->range.lo / scale) <= 1e-9 * std::max(1.0, std::abs(lo)),
                         qPrintable(box->objectName() + QStringLiteral(": minimum %1").arg(lo)));
            if (std::isfinite(f->range.hi))
                QVERIFY2(std::abs(hi - f->range.hi / scale) <= 1e-9 * std::max(1.0, std::abs(hi)),
                         qPrintable(box->objectName() + QStringLiteral(": maximum %1").arg(hi)));
            // (a position's paper value is given per axis: "x = 10 km" and "y = 20 km")
            const QString paper = QString::fromUtf8(f->paper.data(), qsizetype(f->paper.size()));
            QVERIFY2(f->type == scenariofile::FieldType::Point || box->toolTip().contains(paper),
                     qPrintable(box->objectName() + ": " + box->toolTip()));
            ++checked;
        }
    }
    QVERIFY2(checked >= 35, qPrintable(QString::number(checked))); // every number row of the panels
}

// Typing a value outside the field's range is allowed and said while typing ("-50" used to show
// "-0", 999999999999 W was cut to 999999999); leaving the field refuses it in words and keeps the
// value, and the valid values named are the schema's.
void TestUiSchemaFields::outOfRangeInputIsSaidAndRefused()
{
    using panels::NumberSpinBox;
    std::unique_ptr<NumberSpinBox> speed(
        panels::makeNumber(scenariofile::schemaField(SchemaObject::Receiver, "speed_mps"), 1,
                           panels::Shown{QStringLiteral("m/s"), 0, 1e4}));
    speed->setValue(113.0);
    QSignalSpy rejected(speed.get(), &NumberSpinBox::inputRejected);
    speed->show();
    QVERIFY(QTest::qWaitForWindowExposed(speed.get()));
    speed->setFocus();
    speed->selectAll();
    QTest::keyClicks(speed.get(), QStringLiteral("-50"));
    QVERIFY2(speed->text().startsWith(QStringLiteral("-50")), qPrintable(speed->text()));
    QVERIFY(!speed->styleSheet().isEmpty()); // marked while typing
    QTest::keyClick(speed.get(), Qt::Key_Return);
    QCOMPARE(speed->value(), 113.0);
    QCOMPARE(rejected.count(), 1);
    QVERIFY2(speed->rejection().contains(QStringLiteral("(0, 1000] m/s")), qPrintable(speed->rejection()));
    QVERIFY(speed->rejection().contains(QStringLiteral("stays 113")));

    std::unique_ptr<NumberSpinBox> power(panels::makeNumber(
        scenariofile::schemaField(SchemaObject::Transmitter, "avg_power_w"), 2, panels::Shown{QStringLiteral("W"), 0}));
    power->setValue(15.0);
    QSignalSpy refused(power.get(), &NumberSpinBox::inputRejected);
    power->show();
    QVERIFY(QTest::qWaitForWindowExposed(power.get()));
    power->setFocus();
    power->selectAll();
    QTest::keyClicks(power.get(), QStringLiteral("999999999999"));
    QVERIFY2(power->text().startsWith(QStringLiteral("999999999999")), qPrintable(power->text()));
    power->clearFocus(); // clicking away: refused in words, not dropped
    QCOMPARE(power->value(), 15.0);
    QCOMPARE(refused.count(), 1);
    QVERIFY2(power->rejection().contains(QStringLiteral("999999999999")), qPrintable(power->rejection()));

    // In range: accepted, nothing said.
    power->setFocus();
    power->selectAll();
    QTest::keyClicks(power.get(), QStringLiteral("20"));
    QTest::keyClick(power.get(), Qt::Key_Return);
    QCOMPARE(power->value(), 20.0);
    QCOMPARE(refused.count(), 1);
}

// Whole-number fields behave alike: 5000 grid points (range [2, 721]) is typed in full, marked
// and refused in words; a fraction typed in scientific form is never rounded into the value.
void TestUiSchemaFields::outOfRangeIntegerIsSaidAndRefused()
{
    using panels::IntegerSpinBox;
    std::unique_ptr<IntegerSpinBox> grid(
        panels::makeInteger(scenariofile::schemaField(SchemaObject::Policy, "grid_points")));
    grid->setValue(41);
    QSignalSpy rejected(grid.get(), &IntegerSpinBox::inputRejected);
    grid->show();
    QVERIFY(QTest::qWaitForWindowExposed(grid.get()));
    grid->setFocus();
    grid->selectAll();
    QTest::keyClicks(grid.get(), QStringLiteral("5000"));
    QVERIFY2(grid->text().startsWith(QStringLiteral("5000")), qPrintable(grid->text()));
    QVERIFY(!grid->styleSheet().isEmpty());
    QTest::keyClick(grid.get(), Qt::Key_Return);
    QCOMPARE(grid->intValue(), 41);
    QCOMPARE(rejected.count(), 1);
    QVERIFY2(grid->rejection().contains(QStringLiteral("[2, 721]")), qPrintable(grid->rejection()));
    QVERIFY2(grid->rejection().contains(QStringLiteral("stays 41")), qPrintable(grid->rejection()));

    QString fraction = QStringLiteral("2.55e1");
    int position = 0;
    QVERIFY(grid->validate(fraction, position) != QValidator::Acceptable);
    QString whole = QStringLiteral("2e1");
    QCOMPARE(grid->validate(whole, position), QValidator::Acceptable);

    grid->selectAll();
    QTest::keyClicks(grid.get(), QStringLiteral("61"));
    QTest::keyClick(grid.get(), Qt::Key_Return);
    QCOMPARE(grid->intValue(), 61);
    QCOMPARE(rejected.count(), 1);
}

QTEST_MAIN(TestUiSchemaFields)
#include "tst_ui_schemafields.moc"
