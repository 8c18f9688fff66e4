// `msts figures`: the executable writes every figure, non-empty and of the requested size (PNG
// decoded, SVG parsed), replaces an earlier figures folder, refuses bad input with a message
// naming it and leaves no folder after bad input or Ctrl-C; in process, the RMSE comparison chart
// draws the study's values.
// Named tst_ui_ to link msts_ui (QImage, QSvgRenderer, the charts).
#include "sim/MonteCarlo.h"
#include "TestSupport.h"
#include "charts/Palette.h"
#include "charts/RmseComparisonChart.h"
#include "figures/PaperFigures.h"
#include "output/OutputKinds.h"
#include "policy/PolicyRegistry.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineSeries>
#include <QProcess>
#include <QSet>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include "CliProcess.h"

#include <QtTest>

#include <cmath>
#include <csignal>
#include <sys/types.h>

using namespace msts;
using namespace msts::ui;

namespace {

using msts::test::CliResult;
using msts::test::describe;

// As on a machine without a display: the command must choose the offscreen platform itself.
CliResult runMsts(const QStringList &arguments, int timeoutMs = 120000)
{
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.remove(QStringLiteral("QT_QPA_PLATFORM"));
    environment.remove(QStringLiteral("DISPLAY"));
    environment.remove(QStringLiteral("WAYLAND_DISPLAY"));
    return msts::test::runMsts(arguments, timeoutMs, environment);
}


QString paperScenario() { return msts::test::paperScenarioPath(); }

// A short study: two policies, one minute, three runs.
QStringList shortFigures(const QString &out, const QString &format, const QString &size)
{
    return {"figures", paperScenario(), "--policies", "mia,random", "--runs", "3", "--threads", "2",
            "--set", "time.duration_s=60", "--format", format, "--size", size, "--out", out};
}

QStringList expectedFiles(const QString &ext)
{
    QStringList files;
    for (const QString &policy : {QStringLiteral("mia"), QStringLiteral("random")})
        for (const QString &figure : {QStringLiteral("trajectories"), QStringLiteral("headings"), QStringLiteral("error")})
            files << QStringLiteral("%1-%2.%3").arg(policy, figure, ext);
    files << QStringLiteral("comparison-rmse.%1").arg(ext) << QStringLiteral("run.json");
    files.sort();
    return files;
}

QStringList entries(const QString &dir)
{
    return QDir(dir).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System, QDir::Name);
}

// More than a few colours, and more than 2% of the pixels not white: something was drawn.
void verifyNotBlank(const QImage &image, const QString &name)
{
    QSet<QRgb> colours;
    qint64 drawn = 0;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) {
            const QRgb p = image.pixel(x, y);
            colours.insert(p);
            drawn += (p & 0xffffff) != 0xffffff;
        }
    const qint64 sampled = static_cast<qint64>((image.width() + 1) / 2) * ((image.height() + 1) / 2);
    QVERIFY2(colours.size() > 16, qPrintable(QStringLiteral("%1: %2 colours").arg(name).arg(colours.size())));
    QVERIFY2(drawn * 50 > sampled, qPrintable(QStringLiteral("%1: %2 of %3 pixels drawn").arg(name).arg(drawn).arg(sampled)));
}

// The width, height and viewBox the <svg> element declares.
struct SvgHeader {
    QString width, height, viewBox;
    bool ok = false;
};
SvgHeader svgHeader(const QString &path)
{
    QFile file(path);
    SvgHeader header;
    if (!file.open(QIODevice::ReadOnly))
        return header;
    QXmlStreamReader xml(&file);
    bool root = false;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && !root) {
            root = true;
            if (xml.name() != QLatin1String("svg"))
                return header;
            header.width = xml.attributes().value(QLatin1String("width")).toString();
            header.height = xml.attributes().value(QLatin1String("height")).toString();
            header.viewBox = xml.attributes().value(QLatin1String("viewBox")).toString();
        }
    }
    header.ok = root && !xml.hasError();
    return header;
}

// An SVG length in CSS pixels (96 per inch): QSvgGenerator writes millimetres.
double cssPixels(const QString &length)
{
    static const QList<QPair<QString, double>> units{{"mm", 96.0 / 25.4}, {"cm", 96.0 / 2.54}, {"in", 96.0}, {"pt", 96.0 / 72.0}, {"px", 1.0}};
    for (const auto &[suffix, factor] : units)
        if (length.endsWith(suffix))
            return length.chopped(suffix.size()).toDouble() * factor;
    return length.toDouble();
}

} // namespace

class TestUiFigures : public QObject {
    Q_OBJECT

private slots:
    void help();
    void pngAndSvgFigures();
    void figureFilesAreReplaceable();
    void badInput_data();
    void badInput();
    void sigintLeavesNoFolder();
    void comparisonChartDrawsTheStudy();
};

void TestUiFigures::help()
{
    const CliResult top = runMsts({"--help"});
    QVERIFY2(top.finished && top.exitCode == 0, qPrintable(describe(top)));
    QVERIFY(top.out.contains("figures"));
    const CliResult figures = runMsts({"figures", "--help"});
    QVERIFY2(figures.finished && figures.exitCode == 0, qPrintable(describe(figures)));
    QVERIFY(figures.out.startsWith("Usage: msts figures"));
    for (const char *option : {"--policies LIST", "--runs N", "--format png|svg", "--size WxH", "--out DIR", "--set KEY=VALUE"})
        QVERIFY2(figures.out.contains(QLatin1String(option)), option);
}

void TestUiFigures::pngAndSvgFigures()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString out = dir.filePath(QStringLiteral("figures"));

    const CliResult png = runMsts(shortFigures(out, QStringLiteral("png"), QStringLiteral("900x600")));
    QVERIFY2(png.finished && png.exitCode == 0, qPrintable(describe(png)));
    QCOMPARE(entries(out), expectedFiles(QStringLiteral("png")));
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("figures")}); // no temporary folder left
    for (const QString &name : expectedFiles(QStringLiteral("png"))) {
        QVERIFY2(png.out.contains(name), qPrintable(describe(png))); // says what it wrote
        const QString path = QDir(out).filePath(name);
        QVERIFY2(QFileInfo(path).size() > 0, qPrintable(name));
        if (!name.endsWith(QLatin1String(".png")))
            continue;
        const QImage image(path);
        QVERIFY2(!image.isNull(), qPrintable(name));
        QCOMPARE(image.size(), QSize(900, 600));
        verifyNotBlank(image, name);
    }
    QFile runFile(QDir(out).filePath(QStringLiteral("run.json")));
    QVERIFY(runFile.open(QIODevice::ReadOnly));
    const QJsonObject run = QJsonDocument::fromJson(runFile.readAll()).object();
    QCOMPARE(run.value("format").toString(), QStringLiteral("msts-figures"));
    QCOMPARE(run.value("runs").toInt(), 3);
    QCOMPARE(run.value("policies").toArray(), QJsonArray({"mia", "random"}));
    QCOMPARE(run.value("scenario").toObject().value("time").toObject().value("duration_s").toDouble(), 60.0);

    // Again as SVG into the same folder: an earlier figures folder is replaced whole.
    const CliResult svg = runMsts(shortFigures(out, QStringLiteral("svg"), QStringLiteral("800x500")));
    QVERIFY2(svg.finished && svg.exitCode == 0, qPrintable(describe(svg)));
    QCOMPARE(entries(out), expectedFiles(QStringLiteral("svg")));
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("figures")});
    for (const QString &name : expectedFiles(QStringLiteral("svg"))) {
        if (!name.endsWith(QLatin1String(".svg")))
            continue;
        const QString path = QDir(out).filePath(name);
        QVERIFY2(QFileInfo(path).size() > 1000, qPrintable(name));
        const SvgHeader header = svgHeader(path);
        QVERIFY2(header.ok, qPrintable(name));
        QCOMPARE(header.viewBox, QStringLiteral("0 0 800 500"));
        QVERIFY2(std::abs(cssPixels(header.width) - 800.0) < 0.5 && std::abs(cssPixels(header.height) - 500.0) < 0.5,
                 qPrintable(QStringLiteral("%1: width %2, height %3").arg(name, header.width, header.height)));
        QSvgRenderer renderer(path);
        QVERIFY2(renderer.isValid(), qPrintable(name));
        QCOMPARE(renderer.viewBox(), QRect(0, 0, 800, 500));
    }
}

void TestUiFigures::figureFilesAreReplaceable()
{
    // An earlier figures folder is replaced only when OutputKinds knows all its files by name.
    for (const ui::FigureFormat format : {ui::FigureFormat::Png, ui::FigureFormat::Svg})
        for (const std::string &name : ui::paperFigureFiles(policyNames(), format))
            if (name != "run.json")
                QVERIFY2(figuresOutputKind().isFile(QString::fromStdString(name)), name.c_str());
    QVERIFY(!figuresOutputKind().isFile(QStringLiteral("thesis-error.png")));
    QVERIFY(!figuresOutputKind().isFile(QStringLiteral("mia-error.pdf")));
}

void TestUiFigures::badInput_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    const QString scenario = paperScenario();
    const QStringList quick{"--runs", "2", "--set", "time.duration_s=10", "--out"};
    QTest::newRow("unknown policy") << (QStringList{"figures", scenario, "--policies", "mia,nope"} + quick)
                                    << "unknown policy 'nope'";
    QTest::newRow("bad size") << (QStringList{"figures", scenario, "--size", "800by600"} + quick) << "--size";
    QTest::newRow("tiny size") << (QStringList{"figures", scenario, "--size", "20x10"} + quick) << "--size";
    QTest::newRow("bad format") << (QStringList{"figures", scenario, "--format", "jpeg"} + quick) << "--format";
    QTest::newRow("bad runs") << (QStringList{"figures", scenario, "--runs", "0", "--out"}) << "--runs";
    QTest::newRow("missing scenario") << (QStringList{"figures", QStringLiteral(MSTS_SOURCE_DIR "/scenarios/no-such.msts.json")} + quick)
                                      << "no-such.msts.json";
    QTest::newRow("bad override") << (QStringList{"figures", scenario, "--set", "time.step_s=-1"} + quick) << "time.step_s";
    QTest::newRow("no out") << QStringList{"figures", scenario} << "--out DIR is required";
}

void TestUiFigures::badInput()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    if (arguments.last() == QLatin1String("--out"))
        arguments << dir.filePath(QStringLiteral("figures"));
    const CliResult r = runMsts(arguments);
    QVERIFY2(r.finished, qPrintable(describe(r)));
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(message), qPrintable(describe(r)));
    QVERIFY2(entries(dir.path()).isEmpty(), qPrintable(entries(dir.path()).join(", "))); // nothing written
}

void TestUiFigures::sigintLeavesNoFolder()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    QProcess process;
    process.start(QStringLiteral(MSTS_CLI_PATH), {"figures", paperScenario(), "--runs", "100000", "--policies", "mia",
                                                  "--threads", "2", "--out", parent.filePath(QStringLiteral("figures"))});
    QVERIFY(process.waitForStarted(10000));
    // The start line comes after the handler is installed; then let it compute a moment.
    QByteArray err;
    QElapsedTimer waiting;
    waiting.start();
    while (!err.contains("Ctrl-C stops") && waiting.elapsed() < 30000) {
        process.waitForReadyRead(100);
        err += process.readAllStandardError();
    }
    QVERIFY2(err.contains("Ctrl-C stops"), err.constData());
    QTest::qWait(300);
    QCOMPARE(process.state(), QProcess::Running);
    QCOMPARE(::kill(static_cast<pid_t>(process.processId()), SIGINT), 0);
    const bool finished = process.waitForFinished(5000);
    if (!finished)
        process.kill();
    QVERIFY2(finished, "did not stop within 5 s");
    err += process.readAllStandardError();
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(process.exitCode(), 130);
    QVERIFY2(err.contains("interrupted"), err.constData());
    QCOMPARE(entries(parent.path()), QStringList{}); // neither the folder nor a temporary one
}

void TestUiFigures::comparisonChartDrawsTheStudy()
{
    Scenario scenario = test::paperScenario();
    scenario.time.durationS = 20.0;
    MonteCarloOptions options;
    options.policies = {"mia", "fixed"};
    options.runs = 2;
    options.threads = 1;
    const MonteCarloOutcome study = runMonteCarlo(scenario, options);
    QVERIFY2(study.ok, study.error.c_str());
    const MonteCarloSummary summary = summarizeMonteCarlo(study.data);

    RmseComparisonChart chart;
    const int bound = comparisonBoundPolicy(options.policies, scenario);
    QCOMPARE(bound, 0); // the scenario's own policy, mia
    chart.setStudy(study.data, summary, scenario, bound);
    QCOMPARE(chart.lineCount(), 3); // mia, fixed, the PCRLB along mia
    QCOMPARE(chart.lineName(chart.errorLine(1, 0)), QStringLiteral("fixed"));
    QCOMPARE(chart.lineName(chart.boundLine(0)), QStringLiteral("PCRLB along mia"));
    QCOMPARE(chart.lineSeries(chart.errorLine(1, 0)).front()->pen().color(), policyColor(std::string("fixed")));
    QCOMPARE(chart.lineSeries(chart.boundLine(0)).front()->pen().style(), Qt::DashLine);
    QVERIFY(chart.isLogScale() == false);
    const QList<QPointF> fixed = chart.linePoints(chart.errorLine(1, 0));
    QCOMPARE(fixed.size(), 20);
    for (int k = 1; k <= 20; ++k) {
        QCOMPARE(fixed[k - 1].x(), scenario.time.timeAt(k));
        QCOMPARE(fixed[k - 1].y(), summary.steps[study.data.sumIndex(1, 0, k)].positionRmseM);
    }
    chart.setLogScale(true);
    QVERIFY(chart.isLogScale());
    QCOMPARE(chart.lineCount(), 3);
    QCOMPARE(chart.linePoints(chart.boundLine(0)).size(), 20);
    QVERIFY(chart.chart()->title().contains(QStringLiteral("2 runs")));
}

QTEST_MAIN(TestUiFigures)
#include "tst_ui_figures.moc"
