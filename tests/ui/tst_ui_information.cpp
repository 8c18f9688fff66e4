// The information overlays: the heat map is the core's InformationMap of the step shown (the
// selected UAV moved), computed off the GUI thread at most every kMinIntervalMs and drawn under
// everything; the bistatic geometry draws one line per transmitter-target pair and per channel,
// as wide as the channel's SNR.
#include "MainWindow.h"
#include "RunHistory.h"
#include "ScenarioDocument.h"
#include "UiTestSupport.h"
#include "map/InformationOverlay.h"
#include "map/MapScene.h"
#include "run/SimulationController.h"
#include "window/InformationActions.h"
#include "window/ReplayControls.h"

#include <QAction>
#include <QElapsedTimer>
#include <QGraphicsLineItem>
#include <QStandardPaths>
#include <QTest>

using namespace msts;
using namespace msts::ui;
using State = SimulationController::State;

namespace {

QList<QGraphicsLineItem *> visibleLines(QGraphicsScene *scene)
{
    QList<QGraphicsLineItem *> lines;
    for (QGraphicsItem *i : scene->items())
        if (auto *l = dynamic_cast<QGraphicsLineItem *>(i); l && l->isVisible())
            lines.append(l);
    return lines;
}

} // namespace

class TestUiInformation : public QObject {
    Q_OBJECT

  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void heatMapIsTheCoresMapOfTheStepShown();
    void heatMapsAreRateLimited();
    void geometryLinesFollowTheChannels();
    void colourRampIsOrdered();
};

void TestUiInformation::heatMapIsTheCoresMapOfTheStepShown()
{
    MainWindow window;
    window.setInteractive(false);
    window.document()->reset(test::shortPaperScenario(120));
    window.controller()->setSpeed(0);
    window.controller()->run();
    QTRY_COMPARE_WITH_TIMEOUT(window.controller()->state(), State::Finished, 20000);
    window.document()->setSelection({{EntityKind::Receiver, 1}});
    map::InformationOverlay *overlay = window.informationActions()->overlay();
    QCOMPARE(overlay->receiver(), 1);
    window.informationActions()->heatMapAction()->setChecked(true);
    QTRY_VERIFY_WITH_TIMEOUT(!overlay->heatMap().values.empty() && !overlay->isComputing(), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(!overlay->isComputing(), 5000);
    QTest::qWait(2 * map::InformationOverlay::kMinIntervalMs);
    // The map is the core's for the latest step with UAV 2 moved.
    const StepRecord &shown = window.controller()->history().shown();
    const InformationMap expected = informationMap(
        window.document()->scenario(), shown, defaultInformationMapSpec(shown, 1, map::InformationOverlay::kCells));
    QCOMPARE(overlay->heatMap().values, expected.values);

    // A replay step: the map follows it.
    window.replayControls()->showPoint(30);
    QTRY_VERIFY_WITH_TIMEOUT(!overlay->isComputing(), 5000);
    QTest::qWait(2 * map::InformationOverlay::kMinIntervalMs);
    QTRY_VERIFY_WITH_TIMEOUT(!overlay->isComputing(), 5000);
    const StepRecord &step30 = window.controller()->history().recordAt(30);
    QCOMPARE(step30.step, 30);
    const InformationMap atStep30 = informationMap(
        window.document()->scenario(), step30, defaultInformationMapSpec(step30, 1, map::InformationOverlay::kCells));
    QCOMPARE(overlay->heatMap().values, atStep30.values);

    window.informationActions()->heatMapAction()->setChecked(false);
    QVERIFY(overlay->heatMap().values.empty());
}

void TestUiInformation::heatMapsAreRateLimited()
{
    MainWindow window;
    window.setInteractive(false);
    window.document()->reset(test::shortPaperScenario(20000));
    map::InformationOverlay *overlay = window.informationActions()->overlay();
    window.informationActions()->heatMapAction()->setChecked(true);
    window.controller()->setSpeed(0);
    QElapsedTimer clock;
    clock.start();
    window.controller()->run();
    QTest::qWait(1500);
    const qint64 elapsed = clock.elapsed();
    window.controller()->pause();
    const int computed = overlay->heatMapsComputed();
    // Frames come at 40 Hz; heat maps at most one per interval (and one at the start).
    QVERIFY2(computed >= 2, qPrintable(QString::number(computed)));
    QVERIFY2(computed <= elapsed / map::InformationOverlay::kMinIntervalMs + 2,
             qPrintable(QStringLiteral("%1 maps in %2 ms").arg(computed).arg(elapsed)));
}

void TestUiInformation::geometryLinesFollowTheChannels()
{
    MainWindow window;
    window.setInteractive(false);
    window.document()->reset(test::shortPaperScenario(60));
    window.controller()->setSpeed(0);
    window.controller()->run();
    QTRY_COMPARE_WITH_TIMEOUT(window.controller()->state(), State::Finished, 20000);
    const int before = visibleLines(window.mapScene()).size();
    window.informationActions()->geometryAction()->setChecked(true);
    const QList<QGraphicsLineItem *> lines = visibleLines(window.mapScene());
    QCOMPARE(lines.size() - before, 3); // Base -> target, target -> UAV 1, target -> UAV 2
    // The echoes' widths follow their SNR: 1 + SNR / 10 px.
    const StepRecord &last = window.controller()->history().shown();
    int echoes = 0;
    for (QGraphicsLineItem *l : lines)
        for (int i = 0; i < 2; ++i)
            if (l->pen().style() == Qt::SolidLine && l->toolTip().contains(QStringLiteral("UAV %1").arg(i + 1))) {
                QCOMPARE(l->pen().widthF(), std::clamp(1.0 + last.measurements[i].snrDb / 10.0, 1.0, 8.0));
                ++echoes;
            }
    QCOMPARE(echoes, 2);
    window.informationActions()->geometryAction()->setChecked(false);
    QCOMPARE(visibleLines(window.mapScene()).size(), before);
}

void TestUiInformation::colourRampIsOrdered()
{
    // Lightness grows along the ramp (readable in grey and by the colour-blind).
    double previous = -1.0;
    for (int k = 0; k <= 20; ++k) {
        const QColor c = map::heatColor(k / 20.0);
        const double luma = 0.2126 * c.redF() + 0.7152 * c.greenF() + 0.0722 * c.blueF();
        QVERIFY2(luma > previous, qPrintable(QString::number(k)));
        previous = luma;
    }
    QCOMPARE(map::heatColor(std::nan("")).alpha(), 0);
}

QTEST_MAIN(TestUiInformation)
#include "tst_ui_information.moc"
