#include "RunControls.h"

#include "run/SimulationController.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QToolBar>

namespace msts::ui::window {

RunControls::RunControls(SimulationController *controller, QObject *parent)
    : QObject(parent)
    , m_controller(controller)
{
    m_runAction = new QAction(QIcon::fromTheme(QStringLiteral("media-playback-start")), tr("&Run"), this);
    m_runAction->setShortcut(QKeySequence(QStringLiteral("F5")));
    m_runAction->setToolTip(tr("Run the simulation (F5)"));
    connect(m_runAction, &QAction::triggered, m_controller, &SimulationController::run);
    m_pauseAction = new QAction(QIcon::fromTheme(QStringLiteral("media-playback-pause")), tr("&Pause"), this);
    m_pauseAction->setShortcut(QKeySequence(QStringLiteral("F6")));
    m_pauseAction->setToolTip(tr("Pause (F6)"));
    connect(m_pauseAction, &QAction::triggered, m_controller, &SimulationController::pause);
    m_stepAction = new QAction(QIcon::fromTheme(QStringLiteral("media-skip-forward")), tr("S&tep"), this);
    m_stepAction->setShortcut(QKeySequence(QStringLiteral("F10")));
    m_stepAction->setToolTip(tr("Advance one step (F10)"));
    connect(m_stepAction, &QAction::triggered, m_controller, &SimulationController::step);
    m_resetAction = new QAction(QIcon::fromTheme(QStringLiteral("view-refresh")), tr("R&eset"), this);
    m_resetAction->setShortcut(QKeySequence(QStringLiteral("Ctrl+F5")));
    m_resetAction->setToolTip(tr("Back to step 0 (Ctrl+F5)"));
    connect(m_resetAction, &QAction::triggered, m_controller, &SimulationController::reset);

    connect(m_controller, &SimulationController::stateChanged, this, &RunControls::updateRunState);
    updateRunState();
}

void RunControls::addTo(QToolBar *bar)
{
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->addActions(actions());
    bar->addWidget(new QLabel(tr("  Speed ")));
    m_speedCombo = new QComboBox;
    m_speedCombo->addItem(QStringLiteral("1×"), 1);
    m_speedCombo->addItem(QStringLiteral("10×"), 10);
    m_speedCombo->addItem(QStringLiteral("100×"), 100);
    m_speedCombo->addItem(tr("As fast as possible"), 0);
    m_speedCombo->setCurrentIndex(2);
    m_speedCombo->setToolTip(tr("Simulated time per wall-clock time"));
    connect(m_speedCombo, &QComboBox::currentIndexChanged, this,
            [this](int i) { m_controller->setSpeed(m_speedCombo->itemData(i).toInt()); });
    m_controller->setSpeed(100);
    bar->addWidget(m_speedCombo);
}

void RunControls::updateRunState()
{
    using State = SimulationController::State;
    const State s = m_controller->state();
    m_runAction->setEnabled(s != State::Running && s != State::Finished);
    m_pauseAction->setEnabled(s == State::Running);
    m_stepAction->setEnabled(s != State::Running && s != State::Finished);
    m_resetAction->setEnabled(s != State::Idle);
}

} // namespace msts::ui::window
