#include "scenario/JsonScanner.h"

#include <QByteArray>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace msts::scenariofile {

bool JsonScanner::run()
{
    if (m_n >= 3 && std::string_view(m_p, 3) == "\xEF\xBB\xBF")
        m_i = 3;
    skipWhitespace();
    if (m_i >= m_n)
        return fail(0, "the document is empty");
    rootOffset = m_i;
    const PathLink root;
    const std::string rootText;
    const bool rootWanted = m_wanted && m_wanted->paths.count(rootText) != 0;
    if (rootWanted)
        positions[rootText] = m_i;
    if (!value(root, rootWanted ? &rootText : nullptr, 0))
        return false;
    skipWhitespace();
    if (m_i < m_n)
        return fail(m_i, "unexpected " + describeAt(m_i) + " after the end of the document");
    return true;
}

void JsonScanner::findPositions(const WantedPaths &wanted)
{
    QByteArray *const patch = std::exchange(m_patch, nullptr);
    m_wanted = &wanted;
    m_i = 0;
    run();
    m_wanted = nullptr;
    m_patch = patch;
}

bool JsonScanner::fail(qsizetype at, std::string message)
{
    errorOffset = at;
    errorMessage = std::move(message);
    return false;
}

void JsonScanner::skipWhitespace()
{
    while (m_i < m_n && (m_p[m_i] == ' ' || m_p[m_i] == '\t' || m_p[m_i] == '\n' || m_p[m_i] == '\r'))
        ++m_i;
}

qsizetype JsonScanner::endOfText() const
{
    qsizetype i = m_n;
    while (i > 0 && (m_p[i - 1] == ' ' || m_p[i - 1] == '\t' || m_p[i - 1] == '\n' || m_p[i - 1] == '\r'))
        --i;
    return i;
}

std::string JsonScanner::describeAt(qsizetype at) const
{
    if (at >= m_n)
        return "end of the document";
    const auto c = static_cast<unsigned char>(m_p[at]);
    if (c >= 0x20 && c < 0x7f)
        return std::string("'") + static_cast<char>(c) + "'";
    static constexpr char hex[] = "0123456789ABCDEF";
    return std::string("byte 0x") + hex[c >> 4] + hex[c & 0xf];
}

const std::string *JsonScanner::wantedChild(const std::string *parentText, const PathLink &child, std::string &storage,
                               const std::vector<qsizetype> *wantedIndices) const
{
    if (!parentText)
        return nullptr;
    if (child.index >= 0) {
        if (!wantedIndices || std::find(wantedIndices->begin(), wantedIndices->end(), child.index) == wantedIndices->end())
            return nullptr;
        storage = indexPath(*parentText, child.index);
    } else {
        storage = childPath(*parentText, displayKey(child.key));
    }
    return m_wanted->paths.count(storage) != 0 ? &storage : nullptr;
}

bool JsonScanner::tooLarge(const PathLink &link, qsizetype at, const char *container, const char *parts)
{
    const std::string path = link.text();
    return fail(at, (path.empty() ? std::string() : path + ": ") + container + " of more than " +
                        std::to_string(kMaxContainerSize) + " " + parts + "; no scenario holds one that large");
}

void JsonScanner::skipCheckedValue()
{
    int depth = 0;
    while (m_i < m_n) {
        const char c = m_p[m_i];
        if (c == '"') {
            for (++m_i; m_i < m_n && m_p[m_i] != '"'; ++m_i)
                if (m_p[m_i] == '\\')
                    ++m_i;
            ++m_i;
        } else if (c == '{' || c == '[') {
            ++depth;
            ++m_i;
        } else if (c == '}' || c == ']') {
            if (depth == 0)
                return; // the end of the container holding a scalar
            --depth;
            ++m_i;
        } else if (depth == 0 && (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r')) {
            return;
        } else {
            ++m_i;
        }
        if (depth == 0 && (c == '"' || c == '}' || c == ']'))
            return;
    }
}

bool JsonScanner::value(const PathLink &link, const std::string *text, int depth)
{
    if (m_wanted && !text) {
        skipCheckedValue();
        return true;
    }
    if (depth > kMaxNesting)
        return fail(m_i, "nesting too deep");
    if (m_patch && m_unreadDepth == 0 && ++m_values > kMaxValues)
        return fail(m_i, (link.parent ? link.text() + ": " : std::string()) + "more than " +
                             std::to_string(kMaxValues) + " values in the document; no scenario holds that many");
    if (atEnd())
        return fail(endOfText(), "unexpected end of the document; expected a value");
    const char c = peek();
    if (c == '{')
        return object(link, text, depth);
    if (c == '[')
        return array(link, text, depth);
    if (c == '"')
        return string(nullptr);
    if (c == '-' || (c >= '0' && c <= '9'))
        return number(link);
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'))
        return word();
    if (c == '.')
        return fail(m_i, "invalid number: a number must start with a digit (write 0.5, not .5)");
    if (c == '+')
        return fail(m_i, "invalid number: write 1, not +1");
    return fail(m_i, "unexpected " + describeAt(m_i) + "; expected a value");
}

void JsonScanner::patchNull(qsizetype from, qsizetype to)
{
    char *const p = m_patch->data(); // copies the shared text once, at the first patch
    std::memcpy(p + from, "null", 4);
    std::memset(p + from + 4, ' ', static_cast<std::size_t>(to - from - 4));
}

bool JsonScanner::object(const PathLink &link, const std::string *text, int depth)
{
    const qsizetype openAt = m_i++; // '{'
    const KeyList known = m_patch && m_knownKeys ? m_knownKeys(link) : KeyList();
    std::unordered_map<std::string, qsizetype> seen;
    skipWhitespace();
    if (peek() == '}') {
        ++m_i;
        return true;
    }
    for (;;) {
        if (atEnd())
            return fail(endOfText(), "unexpected end of the document: an object is not closed with '}'");
        if (peek() != '"')
            return fail(m_i, "expected a key in double quotes, got " + describeAt(m_i));
        const qsizetype keyAt = m_i;
        std::string key;
        if (!string(&key))
            return false;
        if (static_cast<qsizetype>(seen.size()) >= kMaxContainerSize)
            return tooLarge(link, openAt, "an object", "keys");
        const PathLink child{&link, key, -1};
        if (const auto it = seen.find(key); it != seen.end()) {
            if (!m_wanted) // findPositions: reported by the first scan already
                record(duplicates, {child.text(), keyAt, it->second});
            it->second = keyAt;
        } else {
            seen.emplace(key, keyAt);
        }
        std::string childStorage;
        const std::string *childText = wantedChild(text, child, childStorage);
        if (childText)
            positions[*childText] = keyAt;
        skipWhitespace();
        if (peek() != ':')
            return fail(m_i, "expected ':' after the key " + truncated(jsonQuoted(key)) + ", got " + describeAt(m_i));
        ++m_i;
        skipWhitespace();
        const qsizetype valueStart = m_i;
        const bool unread = !known.empty() && std::find(known.begin(), known.end(), key) == known.end();
        m_unreadDepth += unread;
        if (!value(child, childText, depth + 1))
            return false;
        m_unreadDepth -= unread;
        const qsizetype valueEnd = m_i;
        if (unread && valueEnd - valueStart >= 4) // shorter: at most two values, kept
            patchNull(valueStart, valueEnd);
        skipWhitespace();
        if (atEnd())
            return fail(endOfText(), "unexpected end of the document: an object is not closed with '}'");
        if (peek() == ',') {
            const qsizetype commaAt = m_i++;
            skipWhitespace();
            if (peek() == '}')
                return fail(commaAt, "trailing comma before '}'");
            continue;
        }
        if (peek() == '}') {
            ++m_i;
            return true;
        }
        return fail(valueEnd, "expected ',' or '}' after the value of " + truncated(jsonQuoted(key)) + ", got " +
                                  describeAt(m_i));
    }
}

bool JsonScanner::array(const PathLink &link, const std::string *text, int depth)
{
    const qsizetype openAt = m_i++; // '['
    const std::vector<qsizetype> *wantedIndices = nullptr;
    if (text)
        if (const auto it = m_wanted->elements.find(*text); it != m_wanted->elements.end())
            wantedIndices = &it->second;
    skipWhitespace();
    if (peek() == ']') {
        ++m_i;
        return true;
    }
    for (qsizetype index = 0;; ++index) {
        if (atEnd())
            return fail(endOfText(), "unexpected end of the document: an array is not closed with ']'");
        if (index >= kMaxContainerSize)
            return tooLarge(link, openAt, "an array", "elements");
        const PathLink child{&link, std::string_view(), index};
        std::string childStorage;
        const std::string *childText = wantedChild(text, child, childStorage, wantedIndices);
        if (childText)
            positions[*childText] = m_i;
        if (!value(child, childText, depth + 1))
            return false;
        const qsizetype valueEnd = m_i;
        skipWhitespace();
        if (atEnd())
            return fail(endOfText(), "unexpected end of the document: an array is not closed with ']'");
        if (peek() == ',') {
            const qsizetype commaAt = m_i++;
            skipWhitespace();
            if (peek() == ']')
                return fail(commaAt, "trailing comma before ']'");
            continue;
        }
        if (peek() == ']') {
            ++m_i;
            return true;
        }
        return fail(valueEnd, "expected ',' or ']' after an array element, got " + describeAt(m_i));
    }
}

int JsonScanner::hexDigit(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

int JsonScanner::hex4(qsizetype at) const
{
    if (at + 6 > m_n)
        return -1;
    int v = 0;
    for (qsizetype k = at + 2; k < at + 6; ++k) {
        const int d = hexDigit(m_p[k]);
        if (d < 0)
            return -1;
        v = v * 16 + d;
    }
    return v;
}

void JsonScanner::appendUtf8(std::string &out, char32_t cp)
{
    if (cp < 0x80) {
        out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
        out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
        out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
        out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
        out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
}

qsizetype JsonScanner::utf8Length() const
{
    const auto b = [&](qsizetype k) -> unsigned {
        return m_i + k < m_n ? static_cast<unsigned char>(m_p[m_i + k]) : 0u;
    };
    const auto cont = [&](qsizetype k, unsigned lo = 0x80, unsigned hi = 0xBF) {
        return b(k) >= lo && b(k) <= hi;
    };
    const unsigned c = b(0);
    if (c >= 0xC2 && c <= 0xDF)
        return cont(1) ? 2 : 0;
    if (c == 0xE0)
        return cont(1, 0xA0) && cont(2) ? 3 : 0;
    if (c == 0xED)
        return cont(1, 0x80, 0x9F) && cont(2) ? 3 : 0;
    if (c >= 0xE1 && c <= 0xEF)
        return cont(1) && cont(2) ? 3 : 0;
    if (c == 0xF0)
        return cont(1, 0x90) && cont(2) && cont(3) ? 4 : 0;
    if (c >= 0xF1 && c <= 0xF3)
        return cont(1) && cont(2) && cont(3) ? 4 : 0;
    if (c == 0xF4)
        return cont(1, 0x80, 0x8F) && cont(2) && cont(3) ? 4 : 0;
    return 0;
}

bool JsonScanner::string(std::string *out)
{
    const qsizetype start = m_i++;
    for (;;) {
        if (atEnd())
            return fail(start, "unterminated string (no closing quote)");
        const auto c = static_cast<unsigned char>(m_p[m_i]);
        if (c == '"') {
            ++m_i;
            return true;
        }
        if (c == '\n' || c == '\r')
            return fail(start, "unterminated string (no closing quote before the end of the line)");
        if (c < 0x20)
            return fail(m_i, "control character in a string (write it as an escape, e.g. \\t)");
        if (c == '\\') {
            const char e = m_i + 1 < m_n ? m_p[m_i + 1] : '\0';
            char plain = 0;
            switch (e) {
            case '"': plain = '"'; break;
            case '\\': plain = '\\'; break;
            case '/': plain = '/'; break;
            case 'b': plain = '\b'; break;
            case 'f': plain = '\f'; break;
            case 'n': plain = '\n'; break;
            case 'r': plain = '\r'; break;
            case 't': plain = '\t'; break;
            case 'u': {
                int cp = hex4(m_i);
                if (cp < 0)
                    return fail(m_i, "invalid \\u escape: it needs four hex digits");
                m_i += 6;
                if (cp >= 0xD800 && cp <= 0xDBFF && m_i + 1 < m_n && m_p[m_i] == '\\' && m_p[m_i + 1] == 'u') {
                    const int low = hex4(m_i);
                    if (low >= 0xDC00 && low <= 0xDFFF) {
                        cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                        m_i += 6;
                    }
                }
                if (cp >= 0xD800 && cp <= 0xDFFF)
                    cp = 0xFFFD; // a lone surrogate
                if (out)
                    appendUtf8(*out, static_cast<char32_t>(cp));
                continue;
            }
            default:
                return fail(m_i, "invalid escape sequence in a string (valid: \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX)");
            }
            if (out)
                out->push_back(plain);
            m_i += 2;
            continue;
        }
        if (c < 0x80) {
            if (out)
                out->push_back(static_cast<char>(c));
            ++m_i;
            continue;
        }
        const qsizetype len = utf8Length();
        if (len == 0)
            return fail(m_i, "invalid UTF-8 in a string");
        if (out)
            out->append(m_p + m_i, static_cast<std::size_t>(len));
        m_i += len;
    }
}

bool JsonScanner::number(const PathLink &link)
{
    const qsizetype start = m_i;
    if (peek() == '-')
        ++m_i;
    if (!isDigit(m_i))
        return fail(start, "invalid number: a digit must follow '-'");
    if (peek() == '0') {
        ++m_i;
        if (isDigit(m_i))
            return fail(start, "invalid number: leading zeros are not allowed");
    } else {
        while (isDigit(m_i))
            ++m_i;
    }
    if (peek() == '.') {
        ++m_i;
        if (!isDigit(m_i))
            return fail(start, "invalid number: a digit must follow the decimal point (write 1.0 or 1)");
        while (isDigit(m_i))
            ++m_i;
    }
    bool exponent = false;
    if (peek() == 'e' || peek() == 'E') {
        exponent = true;
        ++m_i;
        if (peek() == '+' || peek() == '-')
            ++m_i;
        if (!isDigit(m_i))
            return fail(start, "invalid number: the exponent has no digits");
        while (isDigit(m_i))
            ++m_i;
    }
    if (m_wanted)
        return true; // findPositions: the first scan checked the value
    // Without an exponent, 300 characters can neither overflow (< 1e300) nor underflow to zero
    // (a non-zero digit among them is >= 1e-300): no conversion needed, the common case.
    if (!exponent && m_i - start <= 300)
        return true;
    // The same conversion QJsonDocument uses: it fails on overflow and on underflow to zero.
    const QByteArray token = QByteArray::fromRawData(m_p + start, m_i - start);
    bool ok = false;
    const double v = token.toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        if (m_patch)
            patchNull(start, m_i);
        if (!m_wanted) // findPositions: reported by the first scan already
            record(badNumbers, {link.text(), start, m_i - start, truncated(token.toStdString())});
    }
    return true;
}

bool JsonScanner::word()
{
    const qsizetype start = m_i;
    while (m_i < m_n && ((m_p[m_i] >= 'a' && m_p[m_i] <= 'z') || (m_p[m_i] >= 'A' && m_p[m_i] <= 'Z') ||
                         (m_p[m_i] >= '0' && m_p[m_i] <= '9') || m_p[m_i] == '_' || m_p[m_i] == '-'))
        ++m_i;
    const std::string_view w(m_p + start, static_cast<std::size_t>(m_i - start));
    if (w == "true" || w == "false" || w == "null")
        return true;
    if (w == "NaN" || w == "nan" || w == "Infinity" || w == "inf")
        // append, not "'" + std::string(w): GCC 12 warns (-Wrestrict, a false positive) on the latter.
        return fail(start, std::string("'").append(w).append("' is not a JSON number; numbers must be finite"));
    return fail(start, "unexpected word '" + truncated(std::string(w)) +
                           "' (strings need double quotes; the literals are true, false and null)");
}

} // namespace msts::scenariofile
