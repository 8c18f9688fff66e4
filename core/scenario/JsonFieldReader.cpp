#include "scenario/JsonFieldReader.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace msts::scenariofile {

void JsonFieldReader::error(std::string path, std::string message, std::vector<std::string> related)
{
    if (full()) {
        ++unlisted;
        return;
    }
    issues.push_back({std::move(path), std::move(message), std::move(related)});
}

std::optional<QJsonValue> JsonFieldReader::member(const QJsonObject &o, std::string_view key)
{
    const auto it = o.constFind(QLatin1StringView(key.data(), static_cast<qsizetype>(key.size())));
    if (it == o.constEnd())
        return std::nullopt;
    return it.value();
}

void JsonFieldReader::checkKeys(const QJsonObject &o, const std::string &path, KeyList allowed)
{
    for (auto it = o.constBegin(); it != o.constEnd(); ++it) {
        const std::string key = it.key().toStdString();
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end())
            continue;
        if (full()) {
            ++unlisted;
            continue;
        }
        std::string message = "unknown key";
        std::string_view best;
        std::size_t bestDistance = 3;
        for (const std::string_view candidate : allowed) {
            const std::optional<std::size_t> distance = editDistance(key, candidate);
            if (!distance)
                continue; // a key this long is no typo of a known one
            std::size_t d = *distance;
            // A near miss, or the key without its unit suffix ("speed" for "speed_mps").
            const bool unitMissing = key.size() >= 3 && candidate.size() > key.size() &&
                                     candidate.compare(0, key.size(), key) == 0 && candidate[key.size()] == '_';
            if (unitMissing)
                d = std::min<std::size_t>(d, 2);
            if (d < bestDistance && (unitMissing || d <= std::max<std::size_t>(1, candidate.size() / 3))) {
                bestDistance = d;
                best = candidate;
            }
        }
        if (!best.empty())
            message += " (did you mean " + jsonQuoted(best) + "?)";
        else
            message += " (known here: " + joinKeys(allowed) + ")";
        error(childPath(path, displayKey(key)), message);
    }
}

std::string JsonFieldReader::joinKeys(KeyList keys)
{
    std::string s;
    for (std::size_t i = 0; i < keys.size(); ++i)
        s += (i ? ", " : "") + std::string(keys[i]);
    return s;
}

std::optional<QJsonObject> JsonFieldReader::section(const QJsonObject &root, std::string_view key)
{
    const auto v = member(root, key);
    if (!v)
        return std::nullopt;
    if (!v->isObject()) {
        error(std::string(key), "must be an object (got " + describe(*v) + ")");
        return std::nullopt;
    }
    return v->toObject();
}

// A finite JSON number; an error naming path otherwise.
bool JsonFieldReader::number(const QJsonValue &v, const std::string &path, double &out)
{
    if (!v.isDouble()) {
        error(path, "must be a number (got " + describe(v) + ")");
        return false;
    }
    const double d = v.toDouble();
    if (!std::isfinite(d)) {
        error(path, "must be a finite number (got " + describe(v) + ")");
        return false;
    }
    out = d;
    return true;
}

bool JsonFieldReader::checkedNumber(const QJsonValue &v, const std::string &path, const Range &range, double &out)
{
    double d = 0.0;
    if (!number(v, path, d))
        return false;
    if (!range.contains(d)) {
        error(path, "must be " + range.text() + " (got " + describe(v) + ")");
        return false;
    }
    out = d;
    return true;
}

// Absent keys keep the default; present ones must be valid (never silently replaced).
bool JsonFieldReader::readNumber(const QJsonObject &o, const std::string &path, std::string_view key,
                                 const Range &range, double &out)
{
    const auto v = member(o, key);
    return v && checkedNumber(*v, childPath(path, key), range, out);
}

bool JsonFieldReader::readNumber(const QJsonObject &o, const std::string &path, const FieldSchema &f, double &out)
{
    return readNumber(o, path, f.key, f.range, out);
}

bool JsonFieldReader::readInteger(const QJsonObject &o, const std::string &path, const FieldSchema &f, int &out)
{
    return readInteger(o, path, f.key, f.range, out);
}

bool JsonFieldReader::readInteger(const QJsonObject &o, const std::string &path, std::string_view key,
                                  const Range &range, int &out)
{
    const auto v = member(o, key);
    if (!v)
        return false;
    const std::string p = childPath(path, key);
    double d = 0.0;
    if (!number(*v, p, d))
        return false;
    if (d != std::trunc(d) || !range.contains(d)) {
        error(p, "must be an integer " + range.text() + " (got " + describe(*v) + ")");
        return false;
    }
    out = static_cast<int>(d);
    return true;
}

bool JsonFieldReader::readBool(const QJsonObject &o, const std::string &path, std::string_view key, bool &out)
{
    const auto v = member(o, key);
    if (!v)
        return false;
    if (!v->isBool()) {
        error(childPath(path, key), "must be true or false (got " + describe(*v) + ")");
        return false;
    }
    out = v->toBool();
    return true;
}

bool JsonFieldReader::readString(const QJsonObject &o, const std::string &path, std::string_view key, std::string &out)
{
    const auto v = member(o, key);
    if (!v)
        return false;
    if (!v->isString()) {
        error(childPath(path, key), "must be a string (got " + describe(*v) + ")");
        return false;
    }
    out = v->toString().toStdString();
    return true;
}

bool JsonFieldReader::readChoice(const QJsonObject &o, const std::string &path, std::string_view key, KeyList choices,
                                 std::string &out)
{
    const auto v = member(o, key);
    if (!v)
        return false;
    const std::string value = v->isString() ? v->toString().toStdString() : std::string();
    if (!v->isString() || std::find(choices.begin(), choices.end(), value) == choices.end()) {
        std::string list;
        for (std::size_t i = 0; i < choices.size(); ++i)
            list += (i ? ", " : "") + jsonQuoted(choices[i]);
        error(childPath(path, key), "must be one of " + list + " (got " + describe(*v) + ")");
        return false;
    }
    out = value;
    return true;
}

bool JsonFieldReader::readVec2(const QJsonObject &o, const std::string &path, const FieldSchema &f, Vec2 &out,
                               bool required)
{
    return readVec2(o, path, f.key, f.range, out, required);
}

bool JsonFieldReader::readVec4(const QJsonObject &o, const std::string &path, const FieldSchema &f, Vec4 &out)
{
    return readVec4(o, path, f.key, f.range, out);
}

bool JsonFieldReader::readVec2(const QJsonObject &o, const std::string &path, std::string_view key, const Range &range,
                               Vec2 &out, bool required)
{
    const auto v = member(o, key);
    if (!v) {
        if (required)
            error(childPath(path, key), "required key is missing (an array [x, y] in m)");
        return false;
    }
    return numberArray<2>(*v, childPath(path, key), range, out, "");
}

bool JsonFieldReader::readVec4(const QJsonObject &o, const std::string &path, std::string_view key, const Range &range,
                               Vec4 &out)
{
    const auto v = member(o, key);
    return v && numberArray<4>(*v, childPath(path, key), range, out, "");
}

} // namespace msts::scenariofile
