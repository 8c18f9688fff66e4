#include "StudyRunner.h"

#include <QtConcurrent/QtConcurrentRun>

#include <exception>

namespace msts::ui {

StudyRunner::StudyRunner(QObject *parent) : QObject(parent) {}

StudyRunner::~StudyRunner() { cancel(); }

void StudyRunner::start(const Scenario &scenario, const std::vector<std::string> &policies, std::int64_t runs)
{
    cancel();
    // The task keeps the job (its atomics) alive; it owns its copies of the scenario and policies.
    auto job = std::make_shared<Job>();
    job->runsTotal.store(runs * static_cast<std::int64_t>(policies.size()));
    m_job = job;
    QFuture<StudyResult> future = QtConcurrent::run([job, scenario, policies, runs] {
        StudyResult study;
        study.scenario = scenario;
        MonteCarloOptions options;
        options.policies = policies;
        options.runs = runs;
        options.cancel = &job->cancel;
        options.progress = [job](std::int64_t done, std::int64_t total) {
            job->runsDone.store(done, std::memory_order_relaxed);
            job->runsTotal.store(total, std::memory_order_relaxed);
        };
        try {
            study.outcome = runMonteCarlo(scenario, options);
            if (study.outcome.ok)
                study.summary = summarizeMonteCarlo(study.outcome.data);
        } catch (const std::exception &e) { // a scenario the core cannot build: said, not a crash
            study.outcome.ok = false;
            study.outcome.error = e.what();
        }
        return study;
    });
    auto *watcher = new QFutureWatcher<StudyResult>(this);
    m_watcher = watcher;
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher] {
        if (watcher == m_watcher) // a cancelled study's watcher is no longer m_watcher
            onFinished();
    });
    watcher->setFuture(future);
}

void StudyRunner::cancel()
{
    if (!m_watcher)
        return;
    QFutureWatcher<StudyResult> *watcher = m_watcher;
    m_watcher = nullptr; // from now on its signal is ignored
    m_job->cancel.store(true);
    watcher->future().waitForFinished(); // the workers stop before their next step
    watcher->deleteLater();
}

std::int64_t StudyRunner::runsDone() const { return m_job ? m_job->runsDone.load(std::memory_order_relaxed) : 0; }

std::int64_t StudyRunner::runsTotal() const { return m_job ? m_job->runsTotal.load(std::memory_order_relaxed) : 0; }

void StudyRunner::onFinished()
{
    QFutureWatcher<StudyResult> *watcher = m_watcher;
    m_watcher = nullptr;
    m_study = watcher->result();
    watcher->deleteLater();
    emit finished();
}

} // namespace msts::ui
