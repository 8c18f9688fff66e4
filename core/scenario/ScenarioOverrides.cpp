#include "scenario/ScenarioOverrides.h"

#include "scenario/JsonScanner.h"
#include "scenario/JsonText.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>

namespace msts::scenariofile {
namespace {

struct PathSegment {
    std::string key;      // for object members; also the text of a dotted number ("receivers.1")
    qsizetype index = -1; // >= 0: an array index
    bool bracketed = false;
};

bool parseKeyPath(const std::string &key, std::vector<PathSegment> &out, std::string &error)
{
    out.clear();
    if (key.empty()) {
        error = "empty key";
        return false;
    }
    std::size_t i = 0;
    for (;;) {
        const std::size_t start = i;
        while (i < key.size() && key[i] != '.' && key[i] != '[')
            ++i;
        const std::string name = key.substr(start, i - start);
        if (name.empty()) {
            error = "empty segment in the key " + truncated(jsonQuoted(key));
            return false;
        }
        PathSegment named;
        named.key = name;
        if (name.size() < 10 && std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; }))
            named.index = std::stol(name); // receivers.1: an index if receivers is an array
        out.push_back(named);
        while (i < key.size() && key[i] == '[') {
            const std::size_t close = key.find(']', i);
            const std::string digits = close == std::string::npos ? std::string() : key.substr(i + 1, close - i - 1);
            if (digits.empty() || digits.size() >= 10 ||
                !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
                error = "malformed index in the key " + truncated(jsonQuoted(key)) + " (write receivers[1] or receivers.1)";
                return false;
            }
            PathSegment seg;
            seg.key = digits;
            seg.index = std::stol(digits);
            seg.bracketed = true;
            out.push_back(seg);
            i = close + 1;
        }
        if (i == key.size())
            return true;
        if (key[i] != '.') {
            error = "malformed key " + truncated(jsonQuoted(key));
            return false;
        }
        ++i;
        if (i == key.size()) {
            error = "empty segment in the key " + truncated(jsonQuoted(key));
            return false;
        }
    }
}

// Sets segs[at..] below node to value. path: the key path of node (normalised: a.b[1].c).
// created: the first path that did not exist before (empty if none); finalPath: the path set.
bool assignPath(QJsonValue &node, const std::vector<PathSegment> &segs, std::size_t at, const QJsonValue &value,
                const std::string &path, std::string &created, std::string &finalPath, std::string &error)
{
    if (at == segs.size()) {
        node = value;
        finalPath = path;
        return true;
    }
    const PathSegment &seg = segs[at];
    const std::string where = path.empty() ? std::string("the document") : path;
    if (seg.bracketed || (seg.index >= 0 && node.isArray())) {
        if (!node.isArray()) {
            error = node.isUndefined() ? path + " does not exist, so it has no element [" + seg.key + "]"
                                       : where + " is not an array (it is " + describe(node) + ")";
            return false;
        }
        QJsonArray a = node.toArray();
        if (seg.index >= a.size()) {
            error = indexPath(path, seg.index) + " does not exist (" + path + " has " + std::to_string(a.size()) +
                    (a.size() == 1 ? " element)" : " elements)");
            return false;
        }
        QJsonValue child = a.at(seg.index);
        if (!assignPath(child, segs, at + 1, value, indexPath(path, seg.index), created, finalPath, error))
            return false;
        a.replace(seg.index, child);
        node = a;
        return true;
    }
    if (node.isUndefined()) {
        node = QJsonObject(); // a missing section is created: `--set policy.standoff_m=2000`
        if (created.empty())
            created = path;
    }
    if (!node.isObject()) {
        error = node.isArray() ? where + " is an array; name an element, e.g. " + indexPath(path, 0)
                               : where + " is " + describe(node) + ", not an object";
        return false;
    }
    QJsonObject o = node.toObject();
    const QString key = QString::fromStdString(seg.key);
    QJsonValue child = o.value(key);
    if (!assignPath(child, segs, at + 1, value, childPath(path, seg.key), created, finalPath, error))
        return false;
    o.insert(key, child);
    node = o;
    return true;
}

// VALUE: a JSON value when it is one, else the plain string.
bool parseOverrideValue(const std::string &text, QJsonValue &out, std::string &error)
{
    const QByteArray wrapped = "[" + QByteArray::fromStdString(text) + "]";
    JsonScanner scan(wrapped);
    if (scan.run()) {
        if (!scan.badNumbers.empty()) {
            error = "number out of range (got " + scan.badNumbers.front().token + ")";
            return false;
        }
        const QJsonArray a = QJsonDocument::fromJson(wrapped).array();
        if (a.size() == 1) {
            out = a.at(0);
            return true;
        }
    }
    out = QString::fromStdString(text);
    return true;
}

} // namespace

void applyOverrides(QJsonValue &root, const std::vector<std::string> &overrides, std::vector<AppliedOverride> &applied,
                    std::vector<ScenarioError> &errors)
{
    const auto plainError = [](std::string message) { return ScenarioError{std::move(message), {}, 0}; };
    for (const std::string &text : overrides) {
        const std::string prefix = "--set " + truncated(text) + ": "; // a long one shortened
        const auto eq = text.find('=');
        if (eq == std::string::npos) {
            errors.push_back(plainError(prefix + "expected KEY=VALUE, e.g. policy.standoff_m=2000"));
            continue;
        }
        const std::string key = text.substr(0, eq);
        std::vector<PathSegment> segs;
        std::string error;
        if (!parseKeyPath(key, segs, error)) {
            errors.push_back(plainError(prefix + error));
            continue;
        }
        QJsonValue value;
        if (!parseOverrideValue(text.substr(eq + 1), value, error)) {
            errors.push_back(plainError(prefix + error));
            continue;
        }
        QJsonValue candidate = root;
        std::string created;
        std::string normalised;
        if (!assignPath(candidate, segs, 0, value, std::string(), created, normalised, error)) {
            errors.push_back(plainError(prefix + error));
            continue;
        }
        root = candidate;
        applied.push_back({text, created.empty() ? normalised : created});
    }
}

} // namespace msts::scenariofile
