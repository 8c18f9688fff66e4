#include "output/ShardManifest.h"

#include "policy/PolicyRegistry.h"

#include <QJsonArray>
#include <QJsonValue>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace msts::output_detail {
namespace {

// The line of a key of run.json, given by its path from the top ({"runs"}, {"shard", "count"}),
// or 0; for messages. In JSON a key is a string followed by ':'.
int keyLine(const QByteArray &text, const std::vector<std::string_view> &path)
{
    std::vector<std::string> keys; // the last key seen at each depth
    int line = 1;
    std::size_t depth = 0;
    const qsizetype n = text.size();
    for (qsizetype i = 0; i < n; ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
        } else if (c == '{' || c == '[') {
            ++depth;
        } else if ((c == '}' || c == ']') && depth > 0) {
            --depth;
        } else if (c == '"') {
            const qsizetype start = i + 1;
            for (++i; i < n && text[i] != '"'; ++i)
                if (text[i] == '\\')
                    ++i;
            qsizetype j = i + 1;
            while (j < n && (text[j] == ' ' || text[j] == '\t' || text[j] == '\r' || text[j] == '\n'))
                ++j;
            if (j >= n || text[j] != ':' || depth == 0)
                continue;
            keys.resize(depth);
            keys[depth - 1] = text.mid(start, i - start).toStdString();
            if (depth == path.size() && std::equal(keys.begin(), keys.end(), path.begin()))
                return line;
        }
    }
    return 0;
}

std::string describeJson(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return v.toBool() ? "true" : "false";
    case QJsonValue::Double: {
        if (v.toDouble() == std::trunc(v.toDouble()) && std::abs(v.toDouble()) < 1e15)
            return std::to_string(static_cast<long long>(v.toDouble())); // 100000000, not 1e+08
        char buf[64];
        const auto end = std::to_chars(buf, buf + sizeof buf, v.toDouble()).ptr;
        return std::string(buf, end);
    }
    case QJsonValue::String: {
        const std::string text = v.toString().left(40).toStdString();
        return "\"" + text + (v.toString().size() > 40 ? "...\"" : "\"");
    }
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: break;
    }
    return "nothing";
}

} // namespace

std::string keyWhere(const std::string &file, const QByteArray &text, const std::vector<std::string_view> &path)
{
    const int line = keyLine(text, path);
    return line > 0 ? file + ":" + std::to_string(line) : file;
}

bool readCount(const QJsonObject &object, const QByteArray &text, const std::string &file,
               const std::vector<std::string_view> &path, std::int64_t lo, std::int64_t hi, std::int64_t &out,
               std::string &error)
{
    const QJsonValue v = object.value(QLatin1StringView(path.back().data(), static_cast<qsizetype>(path.back().size())));
    const double d = v.toDouble();
    if (!v.isDouble() || !std::isfinite(d) || d != std::trunc(d) || d < static_cast<double>(lo)
        || d > static_cast<double>(hi)) {
        std::string name;
        for (const std::string_view key : path) {
            if (!name.empty())
                name += '.';
            name += key;
        }
        error = keyWhere(file, text, path) + ": " + name + ": must be an integer from " + std::to_string(lo) + " to "
                + std::to_string(hi) + " (got " + describeJson(v) + ")";
        return false;
    }
    out = static_cast<std::int64_t>(d);
    return true;
}

bool readPolicies(const QJsonObject &run, const QByteArray &text, const std::string &file,
                  std::vector<std::string> &out, std::string &error)
{
    const QJsonValue v = run.value(QStringLiteral("policies"));
    const std::vector<std::string> &known = policyNames();
    const QJsonArray list = v.toArray();
    bool ok = v.isArray() && !list.isEmpty() && static_cast<std::size_t>(list.size()) <= known.size();
    out.clear();
    for (qsizetype i = 0; ok && i < list.size(); ++i) {
        const std::string name = list.at(i).toString().toStdString();
        ok = list.at(i).isString() && std::find(known.begin(), known.end(), name) != known.end()
             && std::find(out.begin(), out.end(), name) == out.end();
        out.push_back(name);
    }
    if (!ok)
        error = keyWhere(file, text, {"policies"}) + ": policies: must list 1 to " + std::to_string(known.size())
                + " distinct registered policy names (got " + (v.isArray() ? std::to_string(list.size()) + " entries"
                                                                          : describeJson(v)) + ")";
    return ok;
}

} // namespace msts::output_detail
