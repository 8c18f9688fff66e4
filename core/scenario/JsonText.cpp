#include "scenario/JsonText.h"

#include <QJsonArray>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace msts::scenariofile {

std::string shortestNumber(double v)
{
    if (std::isnan(v))
        return "nan";
    if (std::isinf(v))
        return v > 0 ? "inf" : "-inf";
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, res.ptr);
    const auto e = s.find('e');
    if (e == std::string::npos)
        return s;
    std::string exponent = s.substr(e + 1);
    const bool negative = !exponent.empty() && exponent[0] == '-';
    if (!exponent.empty() && (exponent[0] == '-' || exponent[0] == '+'))
        exponent.erase(0, 1);
    const auto firstNonZero = exponent.find_first_not_of('0');
    exponent = firstNonZero == std::string::npos ? "0" : exponent.substr(firstNonZero);
    return s.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

std::string jsonNumber(double v)
{
    if (!std::isfinite(v))
        return "null";
    if (v == std::trunc(v) && std::abs(v) < 1e15)
        return std::to_string(static_cast<long long>(v));
    return shortestNumber(v);
}

std::string jsonQuoted(std::string_view s)
{
    std::string out;
    out.reserve(s.size() + 2);
    out.push_back('"');
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        default:
            if (c < 0x20) {
                static constexpr char hex[] = "0123456789abcdef";
                out += "\\u00";
                out.push_back(hex[c >> 4]);
                out.push_back(hex[c & 0xf]);
            } else {
                out.push_back(ch);
            }
        }
    }
    out.push_back('"');
    return out;
}

std::string childPath(const std::string &parent, std::string_view key)
{
    return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string indexPath(const std::string &parent, qsizetype index)
{
    return parent + "[" + std::to_string(index) + "]";
}

std::string parentPath(const std::string &path)
{
    const auto cut = path.find_last_of(".[");
    return cut == std::string::npos ? std::string() : path.substr(0, cut);
}

bool isWithin(const std::string &path, const std::string &base)
{
    if (base.empty())
        return true;
    if (path.size() < base.size() || path.compare(0, base.size(), base) != 0)
        return false;
    return path.size() == base.size() || path[base.size()] == '.' || path[base.size()] == '[';
}

std::string truncated(std::string s)
{
    constexpr std::size_t kMax = 60;
    if (s.size() > kMax) {
        s.resize(kMax);
        // Do not cut a UTF-8 sequence in half.
        while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80)
            s.pop_back();
        if (!s.empty() && static_cast<unsigned char>(s.back()) >= 0xC0)
            s.pop_back();
        s += "...";
    }
    return s;
}

std::string describe(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return v.toBool() ? "true" : "false";
    case QJsonValue::Double: return shortestNumber(v.toDouble());
    // Only as much as the 60 characters shown needs: the same text, for any size of value.
    case QJsonValue::String: return truncated(jsonQuoted(v.toString().left(64).toStdString()));
    case QJsonValue::Array: {
        std::string s = "[";
        const QJsonArray a = v.toArray();
        for (qsizetype i = 0; i < a.size() && s.size() <= 60; ++i)
            s += (i ? ", " : "") + describe(a.at(i));
        return truncated(s + "]");
    }
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: break;
    }
    return "nothing";
}

std::optional<std::size_t> editDistance(std::string_view a, std::string_view b)
{
    const std::size_t n = a.size(), m = b.size();
    if (n > kMaxSuggestLength || m > kMaxSuggestLength)
        return std::nullopt;
    std::array<std::array<std::size_t, kMaxSuggestLength + 1>, 3> rows;
    for (std::size_t j = 0; j <= m; ++j)
        rows[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        auto &d = rows[i % 3];
        const auto &up = rows[(i - 1) % 3];
        d[0] = i;
        for (std::size_t j = 1; j <= m; ++j) {
            d[j] = std::min({up[j] + 1, d[j - 1] + 1, up[j - 1] + (a[i - 1] != b[j - 1])});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[j] = std::min(d[j], rows[(i - 2) % 3][j - 2] + 1);
        }
    }
    return rows[n % 3][m];
}

std::string displayKey(std::string_view key)
{
    if (key.size() <= kMaxEchoedKey)
        return std::string(key);
    std::size_t cut = 60;
    while (cut > 0 && (static_cast<unsigned char>(key[cut]) & 0xC0) == 0x80)
        --cut; // key[cut] starts the first character left out
    return std::string(key.substr(0, cut)) + "... (" + std::to_string(key.size()) + " bytes)";
}

std::string joinNames(const std::vector<std::string> &names)
{
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i)
        s += (i ? ", " : "") + names[i];
    return s;
}

} // namespace msts::scenariofile
