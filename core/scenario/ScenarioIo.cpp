// Scenario files: the load and save front. A document goes through the strict pre-scan
// (JsonScanner), QJsonDocument, the --set overrides (ScenarioOverrides) and the reader
// (ScenarioReader); every message then gets its file and line (LineIndex).
#include "scenario/ScenarioIo.h"

#include "model/QtStrings.h"
#include "model/WriteError.h"
#include "scenario/JsonScanner.h"
#include "scenario/JsonText.h"
#include "scenario/LineIndex.h"
#include "scenario/ScenarioOverrides.h"
#include "scenario/ScenarioReader.h"
#include "scenario/ScenarioSchema.h"
#include "scenario/ScenarioValidator.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

#include <algorithm>
#include <optional>
#include <unordered_map>

namespace msts {
namespace {

using namespace scenariofile;

constexpr qsizetype kMaxFileBytes = 64 * 1024 * 1024;

// "dir/paper-2010.msts.json" -> "paper-2010".
std::string stemOf(const std::string &sourceName)
{
    std::string base = sourceName.substr(sourceName.find_last_of("/\\") == std::string::npos
                                             ? 0
                                             : sourceName.find_last_of("/\\") + 1);
    for (const std::string_view suffix : {std::string_view(".msts.json"), std::string_view(".json")}) {
        if (base.size() > suffix.size() && base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0) {
            base.resize(base.size() - suffix.size());
            break;
        }
    }
    return base;
}

ScenarioError plainError(std::string message) { return {std::move(message), {}, 0}; }

// The keys ScenarioReader::checkKeys knows in the object at link: the document, its objects,
// and the elements of its arrays of objects.
KeyList checkedKeys(const PathLink &link)
{
    if (!link.parent)
        return keysOf(SchemaObject::Document);
    const bool topMember = link.index < 0 && !link.parent->parent;
    if (topMember && link.key != "transmitters" && link.key != "receivers" && link.key != "targets")
        return keyOrderFor(link.key);
    const bool topArrayElement = link.index >= 0 && link.parent->index < 0 && link.parent->parent &&
                                 !link.parent->parent->parent;
    if (topArrayElement &&
        (link.parent->key == "transmitters" || link.parent->key == "receivers" || link.parent->key == "targets"))
        return keyOrderFor(link.parent->key);
    return {};
}

// Where the issues' key paths (and the paths above them, for issues about keys that are absent)
// start in the text: one more scan, which records only these.
std::unordered_map<std::string, qsizetype> issuePositions(JsonScanner &scan, const std::vector<Issue> &issues)
{
    WantedPaths wanted;
    for (const Issue &issue : issues)
        wanted.add(issue.path);
    if (wanted.paths.empty())
        return {};
    scan.findPositions(wanted);
    return std::move(scan.positions);
}

// Reads at most limit bytes of the file, counting what read() returns: size() is 0 for a pipe, a
// FIFO or a device such as /dev/zero, which would otherwise be read without end. Returns false
// with a message naming the file when it cannot be read or holds more.
bool readBounded(const std::string &path, qsizetype limit, QByteArray &bytes, std::string &error)
{
    QFile file(qs(path));
    if (!file.open(QIODevice::ReadOnly | QIODevice::Unbuffered)) {
        error = path + ": cannot read the scenario file: " + file.errorString().toStdString();
        return false;
    }
    if (!file.isSequential() && file.size() > limit) { // known without reading it
        error = path + ": the file is too large for a scenario (" + std::to_string(file.size()) + " bytes)";
        return false;
    }
    constexpr qsizetype kChunk = 1 << 20;
    bytes.clear();
    if (!file.isSequential()) // room for the last read (which finds the end) without a copy
        bytes.reserve(std::min<qsizetype>(file.size(), limit) + kChunk + 1);
    for (;;) {
        const qsizetype room = std::min<qsizetype>(kChunk, limit + 1 - bytes.size()); // limit + 1: "more"
        const qsizetype at = bytes.size();
        bytes.resize(at + room);
        const qint64 got = file.read(bytes.data() + at, room);
        if (got < 0) {
            error = path + ": cannot read the scenario file: " + file.errorString().toStdString();
            return false;
        }
        bytes.resize(at + got);
        if (bytes.size() > limit) {
            error = path + ": the file is too large for a scenario (more than " + std::to_string(limit) + " bytes)";
            bytes.clear();
            return false;
        }
        if (got == 0)
            return true; // the end of the file
    }
}

// "FILE:LINE:COLUMN: MESSAGE" at a byte offset of the text.
ScenarioError errorAt(const std::string &sourceName, const LineIndex &lines, qsizetype offset,
                      const std::string &message, std::string path = {})
{
    const auto [line, column] = lines.at(offset);
    return {sourceName + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message, std::move(path),
            line};
}

// The document after the strict pre-scan: its object, where the values the scan patched
// (numbers out of range, values of unknown keys) are null, and what the scan reported, by line.
struct ScannedDocument {
    QJsonObject root;
    std::vector<ScenarioError> errors;
    std::vector<std::string> reportedPaths; // the numbers out of range: already reported
};

// Step 1: syntax, numbers out of range, duplicate keys, a root that is an object. nullopt with
// the error that stops everything in `fatal`.
std::optional<ScannedDocument> scanDocument(JsonScanner &scan, const QByteArray &json, const QByteArray &patched,
                                            const LineIndex &lines, const std::string &sourceName, ScenarioError &fatal)
{
    if (!scan.run()) {
        fatal = errorAt(sourceName, lines, scan.errorOffset, scan.errorMessage);
        return std::nullopt;
    }
    ScannedDocument scanned;
    for (const BadNumber &bad : scan.badNumbers) {
        scanned.errors.push_back(errorAt(sourceName, lines, bad.offset,
                                         (bad.path.empty() ? std::string() : bad.path + ": ") +
                                             "number out of range of a double (got " + bad.token + ")",
                                         bad.path));
        scanned.reportedPaths.push_back(bad.path); // the scan patched it: the validator sees null there
    }
    for (const DuplicateKey &dup : scan.duplicates)
        scanned.errors.push_back(errorAt(sourceName, lines, dup.offset,
                                         dup.path + ": duplicate key (first at line " +
                                             std::to_string(lines.at(dup.firstOffset).first) + ")",
                                         dup.path));
    std::stable_sort(scanned.errors.begin(), scanned.errors.end(),
                     [](const ScenarioError &a, const ScenarioError &b) { return a.line < b.line; });

    if (const qsizetype rootAt = scan.rootOffset; json.at(rootAt) != '{') {
        fatal = errorAt(sourceName, lines, rootAt, "a scenario must be a JSON object { ... }");
        return std::nullopt;
    }
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(patched, &parseError);
    if (parseError.error != QJsonParseError::NoError) { // the pre-scan should have caught it
        fatal = errorAt(sourceName, lines, std::max(0, parseError.offset - 1), parseError.errorString().toStdString());
        return std::nullopt;
    }
    scanned.root = doc.object();
    return scanned;
}

// Step 3's messages: an issue goes to the --set that made it (the last one that set its key, or
// a key it depends on), else to its line in the file (its key's, or the nearest enclosing
// one's, for a key that is absent); the file's are sorted by line.
void placeIssues(const ReadScenario &reader, JsonScanner &scan, const LineIndex &lines, const std::string &sourceName,
                 const std::vector<AppliedOverride> &applied, const std::vector<std::string> &reportedPaths,
                 std::vector<ScenarioError> &fileErrors, std::vector<ScenarioError> &setErrors)
{
    const std::unordered_map<std::string, qsizetype> positions = issuePositions(scan, reader.issues);
    for (const Issue &issue : reader.issues) {
        if (std::find(reportedPaths.begin(), reportedPaths.end(), issue.path) != reportedPaths.end())
            continue; // a number out of range, already reported
        const AppliedOverride *by = nullptr;
        for (auto it = applied.rbegin(); it != applied.rend() && !by; ++it) {
            if (isWithin(issue.path, it->root))
                by = &*it;
            for (const std::string &r : issue.related)
                if (!by && isWithin(r, it->root))
                    by = &*it;
        }
        if (by) {
            setErrors.push_back({"--set " + truncated(by->text) + ": " + issue.path + ": " + issue.message, issue.path, 0});
            continue;
        }
        int line = 0;
        for (std::string p = issue.path;; p = parentPath(p)) {
            if (const auto it = positions.find(p); it != positions.end()) {
                line = lines.at(it->second).first;
                break;
            }
            if (p.empty())
                break;
        }
        const std::string where = line > 0 ? sourceName + ":" + std::to_string(line) : sourceName;
        fileErrors.push_back({where + ": " + issue.path + ": " + issue.message, issue.path, line});
    }
    std::stable_sort(fileErrors.begin(), fileErrors.end(),
                     [](const ScenarioError &a, const ScenarioError &b) { return a.line < b.line; });
}

} // namespace

ScenarioLoadResult parseScenario(const QByteArray &json, const std::string &sourceName, const PolicyNames &policies,
                                 const std::vector<std::string> &overrides)
{
    ScenarioLoadResult result;
    const LineIndex lines(json);

    // 1. The strict pre-scan: syntax, numbers out of range, duplicate keys.
    QByteArray patched = json; // shares json's bytes until the scan patches a value
    JsonScanner scan(json, &patched, checkedKeys);
    ScenarioError fatal;
    std::optional<ScannedDocument> scanned = scanDocument(scan, json, patched, lines, sourceName, fatal);
    if (!scanned) {
        result.errors.push_back(std::move(fatal));
        return result;
    }
    result.errors = std::move(scanned->errors);

    // 2. Overrides, in order (a later one wins).
    QJsonValue root = scanned->root;
    std::vector<AppliedOverride> applied;
    std::vector<ScenarioError> overrideErrors;
    applyOverrides(root, overrides, applied, overrideErrors);

    // 3. Validation.
    ReadScenario reader = readScenario(root.toObject(), stemOf(sourceName), policies);
    std::vector<ScenarioError> fileErrors;
    std::vector<ScenarioError> setErrors;
    placeIssues(reader, scan, lines, sourceName, applied, scanned->reportedPaths, fileErrors, setErrors);
    for (auto *list : {&fileErrors, &overrideErrors, &setErrors})
        result.errors.insert(result.errors.end(), list->begin(), list->end());
    if (const std::size_t unlisted = scan.unlisted + reader.unlisted; unlisted > 0)
        result.errors.push_back(plainError(sourceName + ": " + std::to_string(unlisted) + " more error" +
                                           (unlisted == 1 ? "" : "s") + " not listed"));

    if (result.errors.empty())
        result.scenario = std::move(reader.scenario);
    return result;
}

ScenarioLoadResult loadScenarioFile(const std::string &path, const PolicyNames &policies,
                                    const std::vector<std::string> &overrides)
{
    if (QFileInfo(qs(path)).isDir()) {
        ScenarioLoadResult result;
        result.errors.push_back(plainError(path + ": cannot read the scenario file: it is a directory"));
        return result;
    }
    QByteArray bytes;
    std::string error;
    if (!readBounded(path, kMaxFileBytes, bytes, error)) {
        ScenarioLoadResult result;
        result.errors.push_back(plainError(std::move(error)));
        return result;
    }
    return parseScenario(bytes, path, policies, overrides);
}

std::vector<ScenarioError> validateScenario(const Scenario &scenario, const PolicyNames &policies)
{
    // The model's values checked directly (ScenarioValidator): the same rules as a file's, so the
    // same messages (with no line: there is no file).
    const ScenarioIssues read = checkScenario(scenario, policies);
    std::vector<ScenarioError> errors;
    for (const Issue &issue : read.issues)
        errors.push_back({"scenario: " + issue.path + ": " + issue.message, issue.path, 0});
    if (read.unlisted > 0)
        errors.push_back(plainError("scenario: " + std::to_string(read.unlisted) + " more error" +
                                    (read.unlisted == 1 ? "" : "s") + " not listed"));
    return errors;
}

bool saveScenarioFile(const Scenario &scenario, const std::string &path, std::string *error)
{
    QString reason;
    if (!saveFileAtomically(qs(path), serializeScenario(scenario), reason)) {
        if (error)
            *error = path + ": cannot write the scenario file: " + reason.toStdString();
        return false;
    }
    return true;
}

} // namespace msts
