// Scenario files at their limits (core/scenario/ScenarioIo): a stream larger than a scenario may
// be is cut off just past the limit, and one within it loads; a long key is shortened in messages;
// large containers, many errors and many values are reported in few lines of sane length.
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"
#include "ScenarioIoTestSupport.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <memory>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace msts;
using namespace msts::test;

class TestScenarioLimits : public QObject {
    Q_OBJECT

private slots:
    void streamLargerThanTheLimit_data();
    void streamLargerThanTheLimit();
    void loadsFromAFifo();
    void longKeyIsShortenedInMessages_data();
    void longKeyIsShortenedInMessages();
    void largeContainers_data();
    void largeContainers();
    void manyErrorsAreCounted();
    void valuesOfUnknownKeysAreNotKept();
    void tooManyValues();
};

namespace {

const std::string kTooLarge = ": the file is too large for a scenario (more than 67108864 bytes)";

// Writes to a FIFO from a thread: `content`, then (if endless) zeros until the reader closes it.
// Counts the bytes the reader took.
class FifoWriter {
public:
    FifoWriter(const QString &path, QByteArray content, bool endless)
        : m_thread([this, path, content = std::move(content), endless] {
              const int fd = ::open(path.toLocal8Bit().constData(), O_WRONLY); // waits for the reader
              if (fd < 0)
                  return;
              const QByteArray zeros(1 << 16, '\0');
              const QByteArray *chunk = &content;
              for (;;) {
                  const ssize_t n = ::write(fd, chunk->constData(), static_cast<std::size_t>(chunk->size()));
                  if (n <= 0)
                      break; // EPIPE: the reader closed its end
                  m_written += n;
                  if (!endless && m_written >= content.size())
                      break;
                  chunk = &zeros;
              }
              ::close(fd);
          })
    {
    }
    ~FifoWriter() { join(); }
    void join()
    {
        if (m_thread.joinable())
            m_thread.join();
    }
    qint64 written() const { return m_written; }

private:
    std::atomic<qint64> m_written{0};
    std::thread m_thread;
};

} // namespace

void TestScenarioLimits::streamLargerThanTheLimit_data()
{
    QTest::addColumn<bool>("fifo");
    QTest::newRow("/dev/zero (a character device, size 0)") << false;
    QTest::newRow("a FIFO that never ends") << true;
}

void TestScenarioLimits::streamLargerThanTheLimit()
{
    // size() is 0 for these: the limit must count the bytes read (issue 8: /dev/zero grew past
    // 4.8 GB). Reading stops just past the limit: the writer of the FIFO is cut off there.
    QFETCH(bool, fifo);
    ::signal(SIGPIPE, SIG_IGN); // the FIFO's writer sees EPIPE instead
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    std::string path = "/dev/zero";
    std::unique_ptr<FifoWriter> writer;
    if (fifo) {
        path = dir.filePath("endless.msts.json").toStdString();
        QCOMPARE(::mkfifo(path.c_str(), 0600), 0);
        writer = std::make_unique<FifoWriter>(QString::fromStdString(path), QByteArray("{ \"format\": \""), true);
    }
    const ScenarioLoadResult r = loadScenarioFile(path, policyNames());
    QVERIFY(!r.ok());
    QCOMPARE(r.errors.size(), std::size_t(1));
    QCOMPARE(r.errors[0].message, path + kTooLarge);
    if (writer) {
        writer->join();
        // At most the limit + 1 read, plus what the pipe buffered and one chunk in flight.
        QVERIFY2(writer->written() <= 64 * 1024 * 1024 + (2 << 20), qPrintable(QString::number(writer->written())));
        QVERIFY(writer->written() > 64 * 1024 * 1024);
    }
}

void TestScenarioLimits::loadsFromAFifo()
{
    // A stream within the limit loads like a file (bash: msts validate <(generate-scenario)).
    ::signal(SIGPIPE, SIG_IGN);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath("pipe.msts.json").toStdString();
    QCOMPARE(::mkfifo(path.c_str(), 0600), 0);
    FifoWriter writer(QString::fromStdString(path), kMinimal, false);
    const ScenarioLoadResult r = loadScenarioFile(path, policyNames());
    QVERIFY2(r.ok(), qPrintable(allMessages(r)));
    QCOMPARE(r.scenario->receivers.front().name, std::string("Rx"));
    writer.join();
    QCOMPARE(writer.written(), kMinimal.size());
}

void TestScenarioLimits::longKeyIsShortenedInMessages_data()
{
    // A key of 1 MiB: the message names its start and its length, in a line of sane length, and
    // no suggestion is computed for it (the "did you mean" table was per candidate and key length).
    const QByteArray key = "speed_" + QByteArray(1 << 20, 'x');
    const QByteArray shown = "speed_" + QByteArray(54, 'x') + "... (1048582 bytes)";
    QTest::addColumn<QByteArray>("document");
    QTest::addColumn<QString>("expected");
    QByteArray top = kMinimal;
    top.replace("\"version\": 1,", "\"version\": 1,\n  \"" + key + "\": 1,");
    QTest::newRow("unknown top-level key") << top
                                          << QString::fromLatin1(QByteArray(kSource) + ":4: " + shown +
                                                                 ": unknown key (known here: format, version, name, ");
    QByteArray inner = kMinimal;
    inner.replace("\"name\": \"Rx\",", "\"name\": \"Rx\", \"" + key + "\": 1,");
    QTest::newRow("unknown key of a receiver")
        << inner << QString::fromLatin1(QByteArray(kSource) + ":5: receivers[0]." + shown + ": unknown key (known here: name, ");
    QByteArray duplicate = kMinimal;
    duplicate.replace("\"version\": 1,", "\"version\": 1,\n  \"" + key + "\": 1,\n  \"" + key + "\": 2,");
    QTest::newRow("duplicate key") << duplicate
                                   << QString::fromLatin1(QByteArray(kSource) + ":5:3: " + shown + ": duplicate key (first at line 4)");
    QByteArray syntax = kMinimal;
    syntax.replace("\"version\": 1,", "\"version\": 1,\n  \"" + key + "\" 1,");
    QTest::newRow("syntax error after the key")
        << syntax << QString::fromLatin1(QByteArray(kSource) + ":4:1048588: expected ':' after the key \"speed_xxx");
}

void TestScenarioLimits::longKeyIsShortenedInMessages()
{
    QFETCH(QByteArray, document);
    QFETCH(QString, expected);
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QVERIFY(!r.ok());
    for (const ScenarioError &e : r.errors)
        QVERIFY2(e.message.size() < 300, e.message.substr(0, 300).c_str());
    QVERIFY2(std::any_of(r.errors.begin(), r.errors.end(),
                         [&](const ScenarioError &e) { return QString::fromStdString(e.message).startsWith(expected); }),
             qPrintable(allMessages(r)));
    QVERIFY(!allMessages(r).contains("did you mean"));
}

void TestScenarioLimits::largeContainers_data()
{
    // A million elements is read (and rejected where the schema says so, by content); beyond
    // 2^20 elements or keys no scenario can be, and the scan stops there.
    const auto zeros = [](qsizetype n) {
        QByteArray a = "[";
        a.reserve(2 * n + 2);
        for (qsizetype i = 0; i < n; ++i)
            a += i ? ",0" : "0";
        return a + "]";
    };
    const auto keys = [](qsizetype n) {
        QByteArray o = "{";
        for (qsizetype i = 0; i < n; ++i)
            o += (i ? ",\"k" : "\"k") + QByteArray::number(i) + "\":0";
        return o + "}";
    };
    QTest::addColumn<QByteArray>("document");
    QTest::addColumn<QString>("expected");
    QByteArray list = kMinimal;
    list.replace("\"transmitters\": [ { \"name\": \"Tx\", \"position_m\": [0, 0] } ]", "\"transmitters\": " + zeros(1000000));
    QTest::newRow("a million transmitters")
        << list << QString(kSource) + ":4: transmitters: must list 1 to 16 transmitters (got 1000000)";
    QTest::newRow("a million transmitters, element errors")
        << list << QString(kSource) + ":4: transmitters[15]: must be a transmitter object (got 0)";
    QByteArray seed = kMinimal;
    seed.replace("\"version\": 1,", "\"version\": 1, \"seed\": " + zeros(1000000) + ",");
    QTest::newRow("a million-element seed") << seed << QString(kSource) + ":3: seed: must be a number (got [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,...)";
    QByteArray tooLong = kMinimal;
    tooLong.replace("\"version\": 1,", "\"version\": 1, \"seed\": " + zeros((1 << 20) + 1) + ",");
    QTest::newRow("2^20 + 1 elements") << tooLong
                                       << QString(kSource) + ":3:25: seed: an array of more than 1048576 elements; no scenario holds one that large";
    QByteArray manyKeys = kMinimal;
    manyKeys.replace("\"version\": 1,", "\"version\": 1, \"time\": " + keys((1 << 20) + 1) + ",");
    QTest::newRow("2^20 + 1 keys") << manyKeys
                                   << QString(kSource) + ":3:25: time: an object of more than 1048576 keys; no scenario holds one that large";
}

void TestScenarioLimits::largeContainers()
{
    QFETCH(QByteArray, document);
    QFETCH(QString, expected);
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QVERIFY(!r.ok());
    QVERIFY2(r.errors.size() <= 20, qPrintable(QString::number(r.errors.size())));
    QVERIFY2(std::any_of(r.errors.begin(), r.errors.end(),
                         [&](const ScenarioError &e) { return QString::fromStdString(e.message) == expected; }),
             qPrintable(allMessages(r)));
}

void TestScenarioLimits::manyErrorsAreCounted()
{
    // 1000 unknown keys: the first 100 errors are listed, the rest counted in one line.
    QByteArray document = kMinimal;
    QByteArray keys;
    for (int i = 0; i < 1000; ++i)
        keys += "\"colour" + QByteArray::number(i) + "\": 1, ";
    document.replace("\"version\": 1,", "\"version\": 1, " + keys);
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QCOMPARE(r.errors.size(), std::size_t(101));
    QVERIFY2(r.errors[0].message.starts_with(std::string(kSource) + ":3: colour"), r.errors[0].message.c_str());
    QCOMPARE(r.errors.back().message, std::string(kSource) + ": 900 more errors not listed");
}

QByteArray millionZeros()
{
    QByteArray a = "[0";
    a.reserve(2 * 1000000 + 2);
    for (int i = 1; i < 1000000; ++i)
        a += ",0";
    return a + "]";
}

void TestScenarioLimits::valuesOfUnknownKeysAreNotKept()
{
    // Eight million values under unknown keys (more than a document may hold where it is read),
    // at the top and in a receiver: each key is reported, and so is an error after them.
    const QByteArray zeros = millionZeros();
    QByteArray document = kMinimal;
    QByteArray top;
    for (int i = 0; i < 7; ++i)
        top += "\"bulk" + QByteArray::number(i) + "\": " + zeros + ",\n";
    document.replace("\"version\": 1,", "\"version\": 1,\n" + top + "\"seed\": -1,");
    document.replace("\"name\": \"Rx\",", "\"name\": \"Rx\", \"samples\": " + zeros + ",");
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QCOMPARE(r.errors.size(), std::size_t(9));
    for (int i = 0; i < 7; ++i)
        QVERIFY2(r.errors[i].message.starts_with(std::string(kSource) + ":" + std::to_string(4 + i) + ": bulk" +
                                                 std::to_string(i) + ": unknown key"),
                 r.errors[i].message.c_str());
    QVERIFY2(r.errors[7].message.starts_with(std::string(kSource) + ":11: seed: "), r.errors[7].message.c_str());
    QVERIFY2(r.errors[8].message.starts_with(std::string(kSource) + ":13: receivers[0].samples: unknown key"),
             r.errors[8].message.c_str());
}

void TestScenarioLimits::tooManyValues()
{
    // Five million values where the schema reads (the elements of receivers' positions): the scan
    // stops at the 4194305th value of the document, naming its key path.
    const QByteArray zeros = millionZeros();
    QByteArray receivers = "\"receivers\": [";
    for (int i = 0; i < 5; ++i)
        receivers += (i ? ", { \"position_m\": " : "{ \"position_m\": ") + zeros + " }";
    QByteArray document = kMinimal;
    document.replace("\"receivers\": [ { \"name\": \"Rx\", \"position_m\": [1000, 0] } ]", receivers + "]");
    const ScenarioLoadResult r = parseScenario(document, kSource, policyNames());
    QCOMPARE(r.errors.size(), std::size_t(1));
    // Values before it: the document, format, version, transmitters, its object, name, position_m
    // and its 2 elements (9), receivers, then per receiver its object, position_m and 10^6 zeros.
    const qsizetype before = 9 + 1 + 4 * (2 + 1000000) + 2;
    const qsizetype index = (qsizetype(1) << 22) - before; // the element of receivers[4] beyond
    QCOMPARE(QString::fromStdString(r.errors[0].message).section(": ", 1),
             QString("receivers[4].position_m[%1]: more than 4194304 values in the document; no scenario holds that "
                     "many").arg(index));
}

QTEST_GUILESS_MAIN(TestScenarioLimits)
#include "tst_scenariolimits.moc"
