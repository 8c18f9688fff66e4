#include "ScenarioFiles.h"

#include "RememberedFolders.h"
#include "ScenarioDocument.h"
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"

#include <QAction>
#include <QFile>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

namespace msts::ui::window {
namespace {

constexpr int kMaxRecentFiles = 8;
const char *const kScenarioFilter = QT_TRANSLATE_NOOP("msts::ui::window::ScenarioFiles",
                                                      "MSTS scenarios (*.msts.json);;JSON files (*.json)");
const QString kFoldersKey = QStringLiteral("scenarios");

} // namespace

ScenarioFiles::ScenarioFiles(ScenarioDocument *document, QWidget *dialogParent)
    : QObject(dialogParent)
    , m_document(document)
    , m_dialogParent(dialogParent)
{
    m_newAction = new QAction(QIcon::fromTheme(QStringLiteral("document-new")), tr("&New"), this);
    m_newAction->setShortcut(QKeySequence::New);
    m_newAction->setStatusTip(tr("Start a new scenario from the paper's"));
    connect(m_newAction, &QAction::triggered, this, &ScenarioFiles::newScenario);

    m_openAction = new QAction(QIcon::fromTheme(QStringLiteral("document-open")), tr("&Open..."), this);
    m_openAction->setShortcut(QKeySequence::Open);
    connect(m_openAction, &QAction::triggered, this, &ScenarioFiles::openDialog);

    m_saveAction = new QAction(QIcon::fromTheme(QStringLiteral("document-save")), tr("&Save"), this);
    m_saveAction->setShortcut(QKeySequence::Save);
    connect(m_saveAction, &QAction::triggered, this, &ScenarioFiles::save);

    m_saveAsAction = new QAction(tr("Save &As..."), this);
    // The platform's Save As where it has one, and Ctrl+Shift+S everywhere (some have none).
    QList<QKeySequence> saveAs = QKeySequence::keyBindings(QKeySequence::SaveAs);
    if (!saveAs.contains(QKeySequence(QStringLiteral("Ctrl+Shift+S"))))
        saveAs << QKeySequence(QStringLiteral("Ctrl+Shift+S"));
    m_saveAsAction->setShortcuts(saveAs);
    connect(m_saveAsAction, &QAction::triggered, this, &ScenarioFiles::saveAsDialog);

    m_recentMenu = new QMenu(tr("Open &Recent"), dialogParent);
    updateRecentMenu();
}

Scenario ScenarioFiles::defaultScenario()
{
    QFile file(QStringLiteral(":/scenarios/paper-2010.msts.json"));
    file.open(QIODevice::ReadOnly);
    ScenarioLoadResult loaded = parseScenario(file.readAll(), "paper-2010.msts.json", policyNames());
    Scenario s = loaded.ok() ? *loaded.scenario : Scenario{};
    s.name = "untitled";
    return s;
}

void ScenarioFiles::newScenario()
{
    if (!maybeSave())
        return;
    m_document->reset(defaultScenario());
    emit opened();
}

void ScenarioFiles::openDialog()
{
    if (!maybeSave())
        return;
    const QString path =
        QFileDialog::getOpenFileName(m_dialogParent, tr("Open Scenario"), lastFolder(kFoldersKey), tr(kScenarioFilter));
    if (!path.isEmpty())
        openFile(path);
}

bool ScenarioFiles::openFile(const QString &path)
{
    const ScenarioLoadResult loaded = loadScenarioFile(path.toStdString(), policyNames());
    if (!loaded.ok()) {
        QStringList lines;
        for (const ScenarioError &e : loaded.errors)
            lines << QString::fromStdString(e.message);
        emit failed(tr("Cannot open %1").arg(QFileInfo(path).fileName()), lines.join(QLatin1Char('\n')));
        return false;
    }
    m_document->reset(*loaded.scenario, QFileInfo(path).absoluteFilePath());
    rememberFolder(kFoldersKey, path);
    addRecentFile(QFileInfo(path).absoluteFilePath());
    emit opened();
    emit statusMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 4000);
    return true;
}

bool ScenarioFiles::saveTo(const QString &path)
{
    std::string error;
    if (!saveScenarioFile(m_document->scenario(), path.toStdString(), &error)) {
        emit failed(tr("Cannot save"), QString::fromStdString(error));
        return false;
    }
    m_document->setFilePath(QFileInfo(path).absoluteFilePath());
    rememberFolder(kFoldersKey, path);
    addRecentFile(QFileInfo(path).absoluteFilePath());
    emit statusMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 4000);
    return true;
}

bool ScenarioFiles::save()
{
    if (m_document->filePath().isEmpty())
        return saveAsDialog();
    return saveTo(m_document->filePath());
}

bool ScenarioFiles::saveAsDialog()
{
    const QString start = saveAsStartPath(m_document->filePath(), lastFolder(kFoldersKey),
                                          QString::fromStdString(m_document->scenario().name));
    QString path = QFileDialog::getSaveFileName(m_dialogParent, tr("Save Scenario"), start, tr(kScenarioFilter));
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QStringLiteral(".json")))
        path += QStringLiteral(".msts.json");
    return saveTo(path);
}

bool ScenarioFiles::maybeSave()
{
    if (!m_document->isModified() || !m_interactive)
        return true;
    const auto answer = QMessageBox::warning(m_dialogParent, tr("Unsaved Changes"),
                                             tr("The scenario has unsaved changes. Save them?"),
                                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void ScenarioFiles::addRecentFile(const QString &path)
{
    m_recentFiles.removeAll(path);
    m_recentFiles.prepend(path);
    while (m_recentFiles.size() > kMaxRecentFiles)
        m_recentFiles.removeLast();
    updateRecentMenu();
}

void ScenarioFiles::updateRecentMenu()
{
    m_recentMenu->clear();
    for (const QString &path : m_recentFiles)
        m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (maybeSave())
                openFile(path);
        })->setToolTip(path);
    m_recentMenu->setEnabled(!m_recentFiles.isEmpty());
}

void ScenarioFiles::readSettings()
{
    m_recentFiles = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    updateRecentMenu();
}

void ScenarioFiles::writeSettings() const
{
    QSettings().setValue(QStringLiteral("recentFiles"), m_recentFiles);
}

} // namespace msts::ui::window
