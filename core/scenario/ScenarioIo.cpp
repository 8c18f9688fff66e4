#include "scenario/ScenarioIo.h"

#include "model/QtStrings.h"
#include "policy/PolicyRegistry.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonValue>
#include <QSaveFile>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <span>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace msts {

namespace {

constexpr std::string_view kFormat = "msts-scenario";
constexpr int kVersion = 1;
constexpr double kPositionLimitM = 1e7;
constexpr double kMaxSteps = 1e6;
constexpr double kMaxGridEvaluations = 1e7;
constexpr qsizetype kMaxFileBytes = 64 * 1024 * 1024;
constexpr int kMaxNesting = 200;

// Bounds that keep the loader's time and memory linear in the file with a small constant
// (issue 8, point 6), far above anything a scenario holds (its longest array has 64 elements).
constexpr qsizetype kMaxContainerSize = qsizetype(1) << 20; // elements of an array, keys of an object
constexpr std::size_t kMaxSuggestLength = 64;              // "did you mean" only for keys this short
constexpr std::size_t kMaxEchoedKey = 64;                  // longer keys are shortened in messages
constexpr std::size_t kMaxListedErrors = 100;              // of each kind; the rest are counted
// Values QJsonDocument is given, in all (those of unknown keys are not counted: it never sees
// them). A scenario holds a few thousand; 30 million zeros would take it 580 MB and 2.5 s.
constexpr qsizetype kMaxValues = qsizetype(1) << 22;

// ---------------------------------------------------------------------------------------------
// The schema: the keys of every object, in the order of FORMATS.md. Used both to reject unknown
// keys and to write files in a readable order.

using KeyList = std::span<const std::string_view>;

constexpr std::array<std::string_view, 14> kTopKeys{
    "format",      "version",      "name",      "description", "seed",
    "time",        "environment",  "measurement", "transmitters", "receivers",
    "targets",     "filter",       "policy",    "metrics"};
constexpr std::array<std::string_view, 2> kTimeKeys{"step_s", "duration_s"};
constexpr std::array<std::string_view, 1> kEnvironmentKeys{"noise_temperature_k"};
constexpr std::array<std::string_view, 4> kMeasurementKeys{"kind", "noise", "floor_delay_s",
                                                           "floor_doppler_hz"};
constexpr std::array<std::string_view, 10> kTransmitterKeys{
    "name",  "position_m", "velocity_mps", "avg_power_w",       "carrier_hz",
    "gain_db", "pulses",   "ipp_s",        "pulse_alpha_per_s", "losses_db"};
constexpr std::array<std::string_view, 8> kReceiverKeys{
    "name",    "position_m", "heading_deg",     "speed_mps", "max_turn_deg_per_step",
    "gain_db", "noise_figure_db", "mobile"};
constexpr std::array<std::string_view, 8> kTargetKeys{
    "name",   "position_m",    "speed_mps", "heading_deg",
    "rcs_m2", "process_noise", "weight",    "initial_estimate"};
constexpr std::array<std::string_view, 3> kFilterKeys{"process_noise", "initial_covariance",
                                                      "initial_estimate"};
constexpr std::array<std::string_view, 7> kPolicyKeys{"name",        "ecm_weights", "solver",
                                                      "grid_points", "mia_samples", "standoff_m",
                                                      "horizon_steps"};
constexpr std::array<std::string_view, 1> kMetricsKeys{"divergence_m"};

// The key order of an object, chosen by the key it sits under (array elements: the array's key).
KeyList keyOrderFor(std::string_view parentKey)
{
    if (parentKey.empty())
        return kTopKeys;
    if (parentKey == "time")
        return kTimeKeys;
    if (parentKey == "environment")
        return kEnvironmentKeys;
    if (parentKey == "measurement")
        return kMeasurementKeys;
    if (parentKey == "transmitters")
        return kTransmitterKeys;
    if (parentKey == "receivers")
        return kReceiverKeys;
    if (parentKey == "targets")
        return kTargetKeys;
    if (parentKey == "filter")
        return kFilterKeys;
    if (parentKey == "policy")
        return kPolicyKeys;
    if (parentKey == "metrics")
        return kMetricsKeys;
    return {};
}

// ---------------------------------------------------------------------------------------------
// Small text helpers.

// Shortest round-trip form, with a compact exponent: 1e6, 1e-5, 113.13708498984761.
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

// A JSON number token: integral values as plain digits (1500, 10000000000), others shortest.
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

// The path one level up: "a.b[2].c" -> "a.b[2]" -> "a.b" -> "a" -> "".
std::string parentPath(const std::string &path)
{
    const auto cut = path.find_last_of(".[");
    return cut == std::string::npos ? std::string() : path.substr(0, cut);
}

// True when path is base or lies inside it.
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

// How a value appears in messages: -3, true, "mia", [1, 2, 3], null.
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

// Edit distance counting a swap of neighbours as one edit (optimal string alignment), for
// strings of at most kMaxSuggestLength bytes (longer ones: nullopt, so that a megabyte key costs
// nothing). Three rows on the stack, rows i - 2, i - 1 and i, reused round-robin.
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

// A key as it appears in key paths and messages: keys longer than kMaxEchoedKey bytes keep their
// first 60 bytes (whole UTF-8 characters) and say how long they are, so that a megabyte key does
// not make a megabyte message. The pre-scan and the validator both name keys this way.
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

// ---------------------------------------------------------------------------------------------
// Positions: byte offsets to LINE:COL (columns count characters, 1-based).

// Line starts are not stored (a file of newlines would need 8 bytes per byte): a mark every
// kStride bytes holds the line there, where that line starts and its column, so that a lookup
// scans at most kStride bytes.
class LineIndex {
public:
    explicit LineIndex(const QByteArray &text) : m_text(text)
    {
        Mark mark{1, 0, 0};
        qsizetype markAt = 0;
        for (;;) {
            m_marks.push_back(mark);
            const qsizetype next = markAt + kStride;
            if (next > m_text.size())
                break;
            advance(mark, markAt, next);
            markAt = next;
        }
    }
    std::pair<int, int> at(qsizetype offset) const
    {
        offset = std::clamp<qsizetype>(offset, 0, m_text.size());
        const qsizetype markAt = offset / kStride * kStride;
        Mark mark = m_marks[static_cast<std::size_t>(offset / kStride)];
        advance(mark, markAt, offset);
        int column = 1 + static_cast<int>(mark.column);
        if (mark.line == 1 && m_text.startsWith("\xEF\xBB\xBF") && offset >= 3)
            --column; // the byte order mark is no column
        return {mark.line, column};
    }

private:
    static constexpr qsizetype kStride = 4096;
    struct Mark {
        int line = 1;
        qsizetype lineStart = 0;
        qsizetype column = 0; // characters from lineStart to the mark's offset
    };
    // Moves mark from offset `from` to offset `to`.
    void advance(Mark &mark, qsizetype from, qsizetype to) const
    {
        qsizetype countFrom = from;
        for (qsizetype i = from; i < to; ++i)
            if (m_text[i] == '\n') {
                ++mark.line;
                mark.lineStart = i + 1;
                mark.column = 0;
                countFrom = i + 1;
            }
        for (qsizetype i = countFrom; i < to; ++i)
            if ((static_cast<unsigned char>(m_text[i]) & 0xC0) != 0x80)
                ++mark.column;
    }

    const QByteArray &m_text;
    std::vector<Mark> m_marks;
};

// ---------------------------------------------------------------------------------------------
// The pre-scan: a strict JSON (RFC 8259) reader that only records. QJsonDocument accepts some
// things silently (duplicate keys keep the last; `.5`, `1.`, unknown escapes) and fails on numbers
// that overflow without saying which key; this scan finds them with their key paths and exact
// positions, and gives precise syntax errors.
//
// Memory stays linear in the text with a small constant: no string is kept per value. A key path
// is built only when something is reported there (PathLink, a chain on the scanner's stack), the
// numbers and duplicates reported are capped at kMaxListedErrors (the rest are counted), and a
// container of more than kMaxContainerSize elements or keys is an error that stops the scan
// before QJsonDocument would hold it. Where key paths start (for the lines of the validator's
// messages) is recorded only on request: a second scan with the paths wanted (findPositions).

struct BadNumber {
    std::string path;
    qsizetype offset = 0;
    qsizetype length = 0;
    std::string token;
};

struct DuplicateKey {
    std::string path;
    qsizetype offset = 0;
    qsizetype firstOffset = 0;
};

// One step of a key path, linked to its parent: the path's text is made only when needed.
struct PathLink {
    const PathLink *parent = nullptr; // nullptr: the document itself
    std::string_view key;             // an object member's key, when index < 0
    qsizetype index = -1;             // an array element's index

    std::string text() const
    {
        if (!parent)
            return std::string();
        const std::string up = parent->text();
        return index >= 0 ? indexPath(up, index) : childPath(up, displayKey(key));
    }
};

// The key paths findPositions looks for (each with its ancestors), and for each array among them
// the indices of the elements wanted: an array of a million elements then costs a comparison per
// element, not a path string each.
struct WantedPaths {
    std::unordered_set<std::string> paths;
    std::unordered_map<std::string, std::vector<qsizetype>> elements; // array path -> indices wanted

    void add(const std::string &path)
    {
        for (std::string p = path; paths.insert(p).second && !p.empty(); p = parentPath(p)) {
            const auto open = p.find_last_of('[');
            if (p.back() != ']' || open == std::string::npos || open + 2 >= p.size())
                continue;
            const std::string digits = p.substr(open + 1, p.size() - open - 2);
            if (digits.size() < 16 && std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
                elements[p.substr(0, open)].push_back(std::stoll(digits));
        }
    }
};

class JsonScanner {
public:
    // The keys the schema knows in the object at a path; empty when it does not check them.
    using KnownKeys = std::function<KeyList(const PathLink &object)>;

    // patch, when given, is a copy of text in which each number out of range is replaced by a
    // null of the same length (so that offsets stay valid and QJsonDocument reads the rest), as
    // is the value of a key outside knownKeys: never read, it costs QJsonDocument nothing then.
    explicit JsonScanner(const QByteArray &text, QByteArray *patch = nullptr, KnownKeys knownKeys = {})
        : m_p(text.constData()), m_n(text.size()), m_patch(patch), m_knownKeys(std::move(knownKeys))
    {
    }

    bool run()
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

    // Where the given key paths start (the offset of their key, or of the element), in positions.
    void findPositions(const WantedPaths &wanted)
    {
        QByteArray *const patch = std::exchange(m_patch, nullptr);
        m_wanted = &wanted;
        m_i = 0;
        run();
        m_wanted = nullptr;
        m_patch = patch;
    }

    qsizetype errorOffset = 0;
    std::string errorMessage;
    qsizetype rootOffset = 0;
    std::vector<BadNumber> badNumbers;     // the first kMaxListedErrors
    std::vector<DuplicateKey> duplicates;  // the first kMaxListedErrors
    std::size_t unlisted = 0;              // numbers and duplicates beyond those
    std::unordered_map<std::string, qsizetype> positions; // findPositions: key path -> offset

private:
    bool fail(qsizetype at, std::string message)
    {
        errorOffset = at;
        errorMessage = std::move(message);
        return false;
    }
    char peek() const { return m_i < m_n ? m_p[m_i] : '\0'; }
    bool atEnd() const { return m_i >= m_n; }

    template <typename Finding>
    void record(std::vector<Finding> &list, Finding finding)
    {
        if (list.size() < kMaxListedErrors)
            list.push_back(std::move(finding));
        else
            ++unlisted;
    }

    void skipWhitespace()
    {
        while (m_i < m_n && (m_p[m_i] == ' ' || m_p[m_i] == '\t' || m_p[m_i] == '\n' || m_p[m_i] == '\r'))
            ++m_i;
    }

    // Where the document ends, for "unexpected end" errors: just after the last non-blank text.
    qsizetype endOfText() const
    {
        qsizetype i = m_n;
        while (i > 0 && (m_p[i - 1] == ' ' || m_p[i - 1] == '\t' || m_p[i - 1] == '\n' || m_p[i - 1] == '\r'))
            --i;
        return i;
    }

    std::string describeAt(qsizetype at) const
    {
        if (at >= m_n)
            return "end of the document";
        const auto c = static_cast<unsigned char>(m_p[at]);
        if (c >= 0x20 && c < 0x7f)
            return std::string("'") + static_cast<char>(c) + "'";
        static constexpr char hex[] = "0123456789ABCDEF";
        return std::string("byte 0x") + hex[c >> 4] + hex[c & 0xf];
    }

    // The text of a child's path when its parent's is wanted and the child too, else nullptr.
    // Only the second scan (findPositions) wants paths. wantedIndices: the parent array's entry
    // of WantedPaths::elements, nullptr when none of its elements is wanted.
    const std::string *wantedChild(const std::string *parentText, const PathLink &child, std::string &storage,
                                   const std::vector<qsizetype> *wantedIndices = nullptr) const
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

    // A container too large for any scenario: the scan stops (QJsonDocument would need gigabytes).
    bool tooLarge(const PathLink &link, qsizetype at, const char *container, const char *parts)
    {
        const std::string path = link.text();
        return fail(at, (path.empty() ? std::string() : path + ": ") + container + " of more than " +
                            std::to_string(kMaxContainerSize) + " " + parts + "; no scenario holds one that large");
    }

    // Past a value the first scan has checked, without checking it again: findPositions wants
    // nothing inside it (one pass over the bytes, strings skipped with their escapes).
    void skipCheckedValue()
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

    // text: the value's key path when findPositions wants it, else nullptr.
    bool value(const PathLink &link, const std::string *text, int depth)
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

    // Replaces text[from, to) by a null and blanks in the patch.
    void patchNull(qsizetype from, qsizetype to)
    {
        char *const p = m_patch->data(); // copies the shared text once, at the first patch
        std::memcpy(p + from, "null", 4);
        std::memset(p + from + 4, ' ', static_cast<std::size_t>(to - from - 4));
    }

    bool object(const PathLink &link, const std::string *text, int depth)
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

    bool array(const PathLink &link, const std::string *text, int depth)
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

    static int hexDigit(char c)
    {
        if (c >= '0' && c <= '9')
            return c - '0';
        if (c >= 'a' && c <= 'f')
            return c - 'a' + 10;
        if (c >= 'A' && c <= 'F')
            return c - 'A' + 10;
        return -1;
    }

    // Four hex digits after "\u" at m_i + 2; -1 if malformed.
    int hex4(qsizetype at) const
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

    static void appendUtf8(std::string &out, char32_t cp)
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

    // The length of a valid UTF-8 sequence (2-4 bytes) at m_i, or 0.
    qsizetype utf8Length() const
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

    // A string at m_i (on its opening quote); its decoded text goes to out when given.
    bool string(std::string *out)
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

    bool isDigit(qsizetype at) const { return at < m_n && m_p[at] >= '0' && m_p[at] <= '9'; }

    bool number(const PathLink &link)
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

    bool word()
    {
        const qsizetype start = m_i;
        while (m_i < m_n && ((m_p[m_i] >= 'a' && m_p[m_i] <= 'z') || (m_p[m_i] >= 'A' && m_p[m_i] <= 'Z') ||
                             (m_p[m_i] >= '0' && m_p[m_i] <= '9') || m_p[m_i] == '_' || m_p[m_i] == '-'))
            ++m_i;
        const std::string_view w(m_p + start, static_cast<std::size_t>(m_i - start));
        if (w == "true" || w == "false" || w == "null")
            return true;
        if (w == "NaN" || w == "nan" || w == "Infinity" || w == "inf")
            return fail(start, "'" + std::string(w) + "' is not a JSON number; numbers must be finite");
        return fail(start, "unexpected word '" + truncated(std::string(w)) +
                               "' (strings need double quotes; the literals are true, false and null)");
    }

    const char *m_p;
    qsizetype m_n;
    QByteArray *m_patch = nullptr;
    KnownKeys m_knownKeys;
    int m_unreadDepth = 0;   // > 0 inside the value of an unknown key
    qsizetype m_values = 0;  // values counted against kMaxValues
    const WantedPaths *m_wanted = nullptr; // findPositions
    qsizetype m_i = 0;
};

// ---------------------------------------------------------------------------------------------
// Validation: reads the JSON into a Scenario, collecting issues (key path + message).

struct Issue {
    std::string path;
    std::string message;
    std::vector<std::string> related; // other key paths the issue depends on (for --set attribution)
};

struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool loOpen = false;
    bool hiOpen = false;

    bool contains(double v) const
    {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
    bool bounded() const { return std::isfinite(lo) || std::isfinite(hi); }
    std::string text() const
    {
        const bool hasLo = std::isfinite(lo);
        const bool hasHi = std::isfinite(hi);
        if (hasLo && hasHi)
            return std::string("in ") + (loOpen ? "(" : "[") + shortestNumber(lo) + ", " + shortestNumber(hi) +
                   (hiOpen ? ")" : "]");
        if (hasLo)
            return std::string(loOpen ? "> " : ">= ") + shortestNumber(lo);
        if (hasHi)
            return std::string(hiOpen ? "< " : "<= ") + shortestNumber(hi);
        return "any number";
    }
};

Range anyNumber() { return {}; }
Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
Range greaterThan(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
Range closed(double lo, double hi) { return {lo, hi, false, false}; }
Range openClosed(double lo, double hi) { return {lo, hi, true, false}; }

class ScenarioReader {
public:
    std::vector<Issue> issues; // the first kMaxListedErrors
    std::size_t unlisted = 0;  // issues beyond those, only counted

    // Reads the whole document; the result is meaningful only when no issues were found.
    Scenario read(const QJsonObject &root, const std::string &defaultName)
    {
        Scenario s;
        if (!readHeader(root))
            return s; // another format or version: the rest would only add noise
        checkKeys(root, std::string(), kTopKeys);

        s.name = defaultName;
        readString(root, std::string(), "name", s.name);
        readString(root, std::string(), "description", s.description);
        if (const auto v = member(root, "seed")) {
            double seed = 0.0;
            if (number(*v, "seed", seed)) {
                if (seed != std::trunc(seed) || seed < 0.0 || seed >= 9007199254740992.0)
                    error("seed", "must be an integer in [0, 2^53) (got " + describe(*v) + ")");
                else
                    s.seed = static_cast<std::uint64_t>(seed);
            }
        }

        if (const auto o = section(root, "time")) {
            checkKeys(*o, "time", kTimeKeys);
            readNumber(*o, "time", "step_s", openClosed(0.0, 60.0), s.time.stepS);
            readNumber(*o, "time", "duration_s", greaterThan(0.0), s.time.durationS);
        }
        checkStepCount(s.time);

        if (const auto o = section(root, "environment")) {
            checkKeys(*o, "environment", kEnvironmentKeys);
            readNumber(*o, "environment", "noise_temperature_k", openClosed(0.0, 1e4), s.noiseTemperatureK);
        }

        if (const auto o = section(root, "measurement")) {
            checkKeys(*o, "measurement", kMeasurementKeys);
            std::string kind = "delay";
            if (readChoice(*o, "measurement", "kind", {"delay", "tdoa"}, kind))
                s.measurement.kind = kind == "tdoa" ? MeasurementKind::Tdoa : MeasurementKind::Delay;
            readBool(*o, "measurement", "noise", s.measurement.noise);
            readNumber(*o, "measurement", "floor_delay_s", atLeast(0.0), s.measurement.floorDelayS);
            readNumber(*o, "measurement", "floor_doppler_hz", atLeast(0.0), s.measurement.floorDopplerHz);
        }

        readList(root, "transmitters", "transmitter", 16, [&](const QJsonObject &o, const std::string &p) {
            s.transmitters.push_back(readTransmitter(o, p));
        });
        readList(root, "receivers", "receiver", 64, [&](const QJsonObject &o, const std::string &p) {
            s.receivers.push_back(readReceiver(o, p));
        });
        readList(root, "targets", "target", 32, [&](const QJsonObject &o, const std::string &p) {
            s.targets.push_back(readTarget(o, p));
        });
        checkUniqueNames();

        if (const auto o = section(root, "filter")) {
            checkKeys(*o, "filter", kFilterKeys);
            readVec4(*o, "filter", "process_noise", atLeast(0.0), s.filter.processNoise);
            readVec4(*o, "filter", "initial_covariance", greaterThan(0.0), s.filter.initialCovariance);
            if (const auto v = member(*o, "initial_estimate"))
                readInitialEstimate(*v, "filter.initial_estimate", s.filter.initialEstimate);
        }

        if (const auto o = section(root, "policy"))
            readPolicy(*o, root, s);

        if (const auto o = section(root, "metrics")) {
            checkKeys(*o, "metrics", kMetricsKeys);
            readNumber(*o, "metrics", "divergence_m", greaterThan(0.0), s.divergenceM);
        }
        return s;
    }

private:
    std::vector<std::pair<std::string, std::string>> m_names; // (name, key path of the name)

    void error(std::string path, std::string message, std::vector<std::string> related = {})
    {
        if (full()) {
            ++unlisted;
            return;
        }
        issues.push_back({std::move(path), std::move(message), std::move(related)});
    }
    // True when further issues are only counted (a document of a million unknown keys would
    // otherwise keep a million messages, and compute a million suggestions).
    bool full() const { return issues.size() >= kMaxListedErrors; }

    static std::optional<QJsonValue> member(const QJsonObject &o, std::string_view key)
    {
        const auto it = o.constFind(QLatin1StringView(key.data(), static_cast<qsizetype>(key.size())));
        if (it == o.constEnd())
            return std::nullopt;
        return it.value();
    }

    void checkKeys(const QJsonObject &o, const std::string &path, KeyList allowed)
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

    static std::string joinKeys(KeyList keys)
    {
        std::string s;
        for (std::size_t i = 0; i < keys.size(); ++i)
            s += (i ? ", " : "") + std::string(keys[i]);
        return s;
    }

    static std::string typeName(const QJsonValue &v)
    {
        switch (v.type()) {
        case QJsonValue::Null: return "null";
        case QJsonValue::Bool: return "a boolean";
        case QJsonValue::Double: return "a number";
        case QJsonValue::String: return "a string";
        case QJsonValue::Array: return "an array";
        case QJsonValue::Object: return "an object";
        case QJsonValue::Undefined: break;
        }
        return "nothing";
    }

    // format and version; false when the document is of another format or version.
    bool readHeader(const QJsonObject &root)
    {
        bool sameFormat = true;
        if (const auto v = member(root, "format")) {
            if (!v->isString() || v->toString().toStdString() != kFormat) {
                error("format", "must be " + jsonQuoted(kFormat) + " (got " + describe(*v) + ")");
                sameFormat = false;
            }
        } else {
            error("format", "required key is missing (must be " + jsonQuoted(kFormat) + ")");
        }
        if (const auto v = member(root, "version")) {
            if (!v->isDouble() || v->toDouble() != std::trunc(v->toDouble())) {
                error("version", "must be the integer " + std::to_string(kVersion) + " (got " + describe(*v) + ")");
                sameFormat = false;
            } else if (v->toDouble() != kVersion) {
                error("version", "unsupported version " + describe(*v) + "; this program reads version " +
                                     std::to_string(kVersion));
                sameFormat = false;
            }
        } else {
            error("version", "required key is missing (must be " + std::to_string(kVersion) + ")");
        }
        return sameFormat;
    }

    std::optional<QJsonObject> section(const QJsonObject &root, std::string_view key)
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
    bool number(const QJsonValue &v, const std::string &path, double &out)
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

    bool checkedNumber(const QJsonValue &v, const std::string &path, const Range &range, double &out)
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
    bool readNumber(const QJsonObject &o, const std::string &path, std::string_view key, const Range &range,
                    double &out)
    {
        const auto v = member(o, key);
        return v && checkedNumber(*v, childPath(path, key), range, out);
    }

    bool readInteger(const QJsonObject &o, const std::string &path, std::string_view key, const Range &range,
                     int &out)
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

    bool readBool(const QJsonObject &o, const std::string &path, std::string_view key, bool &out)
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

    bool readString(const QJsonObject &o, const std::string &path, std::string_view key, std::string &out)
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

    bool readChoice(const QJsonObject &o, const std::string &path, std::string_view key,
                    const std::vector<std::string> &choices, std::string &out)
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

    // An array of exactly N numbers, each in range; out changes only when all are valid.
    template <int N>
    bool numberArray(const QJsonValue &v, const std::string &path, const Range &range,
                     Eigen::Matrix<double, N, 1> &out, const char *what)
    {
        if (!v.isArray() || v.toArray().size() != N) {
            error(path, std::string("must be an array of ") + std::to_string(N) + " numbers" + what + " (got " +
                            describe(v) + ")");
            return false;
        }
        const QJsonArray a = v.toArray();
        Eigen::Matrix<double, N, 1> value;
        bool ok = true;
        for (int i = 0; i < N; ++i)
            ok = checkedNumber(a.at(i), indexPath(path, i), range, value(i)) && ok;
        if (ok)
            out = value;
        return ok;
    }

    bool readVec2(const QJsonObject &o, const std::string &path, std::string_view key, const Range &range,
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

    bool readVec4(const QJsonObject &o, const std::string &path, std::string_view key, const Range &range,
                  Vec4 &out)
    {
        const auto v = member(o, key);
        return v && numberArray<4>(*v, childPath(path, key), range, out, "");
    }

    void readInitialEstimate(const QJsonValue &v, const std::string &path, InitialEstimate &out)
    {
        if (v.isString() && v.toString() == QLatin1StringView("truth")) {
            out = {InitialEstimateKind::Truth, Vec4::Zero()};
            return;
        }
        if (v.isString() && v.toString() == QLatin1StringView("perturbed")) {
            out = {InitialEstimateKind::Perturbed, Vec4::Zero()};
            return;
        }
        if (!v.isArray()) {
            error(path, "must be \"truth\", \"perturbed\" or an array [x, y, vx, vy] (got " + describe(v) + ")");
            return;
        }
        Vec4 value = Vec4::Zero();
        if (!numberArray<4>(v, path, anyNumber(), value, " [x, y, vx, vy]"))
            return;
        bool ok = true;
        for (int i = 0; i < 2; ++i) {
            if (std::abs(value(i)) > kPositionLimitM) {
                error(indexPath(path, i), "must be " + closed(-kPositionLimitM, kPositionLimitM).text() +
                                              " (got " + shortestNumber(value(i)) + ")");
                ok = false;
            }
        }
        if (ok)
            out = {InitialEstimateKind::Explicit, value};
    }

    void readName(const QJsonObject &o, const std::string &path, std::string &out)
    {
        const std::string p = childPath(path, "name");
        const auto v = member(o, "name");
        if (!v) {
            error(p, "required key is missing (a non-empty string)");
            return;
        }
        if (!v->isString()) {
            error(p, "must be a non-empty string (got " + describe(*v) + ")");
            return;
        }
        out = v->toString().toStdString();
        if (out.empty()) {
            error(p, "must not be empty");
            return;
        }
        m_names.emplace_back(out, p);
    }

    void checkUniqueNames()
    {
        for (std::size_t i = 0; i < m_names.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                if (m_names[i].first == m_names[j].first) {
                    error(m_names[i].second, "duplicate name " + jsonQuoted(m_names[i].first) + " (also " +
                                                 m_names[j].second +
                                                 "); names must be unique across transmitters, receivers and targets",
                          {m_names[j].second});
                    break;
                }
    }

    template <typename ReadElement>
    void readList(const QJsonObject &root, std::string_view key, std::string_view noun, int maxCount,
                  ReadElement readElement)
    {
        const std::string path(key);
        const auto v = member(root, key);
        if (!v) {
            error(path, "required key is missing (an array of 1 to " + std::to_string(maxCount) + " " +
                            std::string(noun) + "s)");
            return;
        }
        if (!v->isArray()) {
            error(path, "must be an array of " + std::string(noun) + " objects (got " + describe(*v) + ")");
            return;
        }
        const QJsonArray a = v->toArray();
        if (a.isEmpty() || a.size() > maxCount)
            error(path, "must list 1 to " + std::to_string(maxCount) + " " + std::string(noun) + "s (got " +
                            std::to_string(a.size()) + ")");
        // Elements past the limit are not read: the count is the error there (and a list of a
        // million would otherwise give a million more).
        for (qsizetype i = 0; i < std::min<qsizetype>(a.size(), maxCount); ++i) {
            const std::string p = indexPath(path, i);
            if (!a.at(i).isObject()) {
                error(p, "must be a " + std::string(noun) + " object (got " + describe(a.at(i)) + ")");
                continue;
            }
            readElement(a.at(i).toObject(), p);
        }
    }

    static Range positionRange() { return closed(-kPositionLimitM, kPositionLimitM); }

    Transmitter readTransmitter(const QJsonObject &o, const std::string &p)
    {
        Transmitter t;
        checkKeys(o, p, kTransmitterKeys);
        readName(o, p, t.name);
        readVec2(o, p, "position_m", positionRange(), t.positionM, true);
        readVec2(o, p, "velocity_mps", anyNumber(), t.velocityMps, false);
        readNumber(o, p, "avg_power_w", openClosed(0.0, 1e9), t.avgPowerW);
        readNumber(o, p, "carrier_hz", closed(1e6, 1e12), t.carrierHz);
        readNumber(o, p, "gain_db", closed(-50.0, 80.0), t.gainDb);
        readInteger(o, p, "pulses", closed(1.0, 1e6), t.pulses);
        const bool ippOk = readNumber(o, p, "ipp_s", openClosed(0.0, 1.0), t.ippS) || !member(o, "ipp_s");
        const bool alphaOk = readNumber(o, p, "pulse_alpha_per_s", greaterThan(0.0), t.pulseAlphaPerS) ||
                             !member(o, "pulse_alpha_per_s");
        if (ippOk && alphaOk && t.pulseAlphaPerS * t.ippS < 10.0)
            error(childPath(p, "pulse_alpha_per_s"),
                  "pulse_alpha_per_s * ipp_s must be >= 10 (got " + shortestNumber(t.pulseAlphaPerS) + " * " +
                      shortestNumber(t.ippS) + " = " + shortestNumber(t.pulseAlphaPerS * t.ippS) + ")",
                  {childPath(p, "ipp_s")});
        readNumber(o, p, "losses_db", closed(0.0, 100.0), t.lossesDb);
        return t;
    }

    Receiver readReceiver(const QJsonObject &o, const std::string &p)
    {
        Receiver r;
        checkKeys(o, p, kReceiverKeys);
        readName(o, p, r.name);
        readVec2(o, p, "position_m", positionRange(), r.positionM, true);
        readNumber(o, p, "heading_deg", anyNumber(), r.headingDeg);
        // A mobile receiver must move; one that stays put may have any speed >= 0 (it is unused).
        // When `mobile` itself is invalid (reported), only the weaker rule is checked.
        const bool mobileKnown = readBool(o, p, "mobile", r.mobile) || !member(o, "mobile");
        readNumber(o, p, "speed_mps", mobileKnown && r.mobile ? openClosed(0.0, 1000.0) : atLeast(0.0),
                   r.speedMps);
        readNumber(o, p, "max_turn_deg_per_step", openClosed(0.0, 180.0), r.maxTurnDegPerStep);
        readNumber(o, p, "gain_db", closed(-50.0, 80.0), r.gainDb);
        readNumber(o, p, "noise_figure_db", closed(0.0, 50.0), r.noiseFigureDb);
        return r;
    }

    Target readTarget(const QJsonObject &o, const std::string &p)
    {
        Target t;
        checkKeys(o, p, kTargetKeys);
        readName(o, p, t.name);
        readVec2(o, p, "position_m", positionRange(), t.positionM, true);
        readNumber(o, p, "speed_mps", closed(0.0, 1e4), t.speedMps);
        readNumber(o, p, "heading_deg", anyNumber(), t.headingDeg);
        readNumber(o, p, "rcs_m2", openClosed(0.0, 1e6), t.rcsM2);
        readVec4(o, p, "process_noise", atLeast(0.0), t.processNoise);
        readNumber(o, p, "weight", greaterThan(0.0), t.weight);
        if (const auto v = member(o, "initial_estimate")) {
            InitialEstimate estimate;
            const std::size_t before = issues.size();
            readInitialEstimate(*v, childPath(p, "initial_estimate"), estimate);
            if (issues.size() == before)
                t.initialEstimate = estimate;
        }
        return t;
    }

    void readPolicy(const QJsonObject &o, const QJsonObject &root, Scenario &s)
    {
        const std::string p = "policy";
        checkKeys(o, p, kPolicyKeys);
        if (const auto v = member(o, "name")) {
            const auto &known = policyNames();
            const std::string name = v->isString() ? v->toString().toStdString() : std::string();
            if (!v->isString() || std::find(known.begin(), known.end(), name) == known.end())
                error("policy.name", "unknown policy " + describe(*v) + " (known: " + joinNames(known) + ")");
            else
                s.policy.name = name;
        }
        if (const auto v = member(o, "ecm_weights")) {
            Vec4 w = s.policy.ecmWeights;
            if (numberArray<4>(*v, "policy.ecm_weights", atLeast(0.0), w, "")) {
                if ((w.array() == 0.0).all())
                    error("policy.ecm_weights", "must not be all zero (got " + describe(*v) + ")");
                else
                    s.policy.ecmWeights = w;
            }
        }
        std::string solver;
        if (readChoice(o, p, "solver", {"grid", "quasi-newton", "auto"}, solver))
            s.policy.solver = solver == "grid"           ? SolverKind::Grid
                              : solver == "quasi-newton" ? SolverKind::QuasiNewton
                                                         : SolverKind::Auto;
        const bool gridOk = readInteger(o, p, "grid_points", closed(2.0, 721.0), s.policy.gridPoints) ||
                            !member(o, "grid_points");
        if (const auto v = member(o, "mia_samples")) {
            // M: the transmitters as listed (a wrong list is reported on its own).
            const auto tx = member(root, "transmitters");
            const qsizetype m = tx && tx->isArray() ? std::max<qsizetype>(1, tx->toArray().size()) : 1;
            const double lo = 4.0 * static_cast<double>(m) + 1.0;
            if (v->isString() && v->toString() == QLatin1StringView("auto")) {
                s.policy.miaSamples = 0;
            } else if (!v->isDouble() || !std::isfinite(v->toDouble()) || v->toDouble() != std::trunc(v->toDouble()) ||
                       !closed(lo, 1000.0).contains(v->toDouble())) {
                error("policy.mia_samples", "must be \"auto\" or an integer " + closed(lo, 1000.0).text() + " (got " +
                                                describe(*v) + "); at least 4M + 1 = " + shortestNumber(lo) +
                                                " for M = " + std::to_string(m) +
                                                (m == 1 ? " transmitter" : " transmitters"),
                      {"transmitters"});
            } else {
                s.policy.miaSamples = static_cast<int>(v->toDouble());
            }
        }
        readNumber(o, p, "standoff_m", atLeast(0.0), s.policy.standoffM);
        int horizon = 1;
        if (readInteger(o, p, "horizon_steps", atLeast(1.0), horizon)) {
            if (horizon != 1)
                error("policy.horizon_steps",
                      "receding horizon is not implemented yet; must be 1 (got " + std::to_string(horizon) + ")");
            else
                s.policy.horizonSteps = horizon;
        }

        // The grid solver evaluates grid_points^(mobile receivers) heading combinations.
        const int mobile = s.mobileReceiverCount();
        if (gridOk && s.resolvedSolver() == SolverKind::Grid) {
            const double evaluations = std::pow(static_cast<double>(s.policy.gridPoints), mobile);
            if (evaluations > kMaxGridEvaluations)
                error("policy.grid_points",
                      "the grid solver with " + std::to_string(s.policy.gridPoints) + " points for each of " +
                          std::to_string(mobile) + " mobile receivers evaluates " +
                          std::to_string(s.policy.gridPoints) + "^" + std::to_string(mobile) + " = " +
                          shortestNumber(evaluations) + " headings, more than " +
                          shortestNumber(kMaxGridEvaluations) +
                          "; use \"solver\": \"quasi-newton\" (or \"auto\"), or fewer grid points",
                      {"policy.solver"});
        }
    }

    void checkStepCount(const TimeConfig &time)
    {
        const double ratio = time.durationS / time.stepS;
        const double steps = std::round(ratio);
        const std::vector<std::string> related{"time.step_s"};
        if (std::abs(ratio - steps) > 1e-9 * std::max(1.0, ratio))
            error("time.duration_s", "must be a whole number of steps: duration_s / step_s = " +
                                         shortestNumber(time.durationS) + " / " + shortestNumber(time.stepS) + " = " +
                                         shortestNumber(ratio),
                  related);
        else if (steps < 1.0)
            error("time.duration_s", "must be at least one step (step_s = " + shortestNumber(time.stepS) + ")",
                  related);
        else if (steps > kMaxSteps)
            error("time.duration_s", "must be at most " + shortestNumber(kMaxSteps) +
                                         " steps (got duration_s / step_s = " + shortestNumber(steps) + ")",
                  related);
    }
};

// ---------------------------------------------------------------------------------------------
// --set KEY=VALUE overrides.

struct PathSegment {
    std::string key;      // for object members; also the text of a dotted number ("receivers.1")
    qsizetype index = -1; // >= 0: an array index
    bool bracketed = false;
};

struct AppliedOverride {
    std::string text; // as given, e.g. "receivers.1.speed_mps=-3"
    std::string root; // key path its value (and anything it created) lives under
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

// ---------------------------------------------------------------------------------------------
// Writing.

bool isScalar(const QJsonValue &v) { return !v.isArray() && !v.isObject(); }

bool isFlat(const QJsonValue &v) // a scalar or an array of scalars
{
    if (v.isObject())
        return false;
    if (!v.isArray())
        return true;
    const QJsonArray a = v.toArray();
    return std::all_of(a.begin(), a.end(), [](const QJsonValue &e) { return isScalar(e); });
}

std::vector<QString> orderedKeys(const QJsonObject &o, std::string_view parentKey)
{
    std::vector<QString> keys;
    for (const std::string_view k : keyOrderFor(parentKey)) {
        const QString key = QString::fromLatin1(k.data(), static_cast<qsizetype>(k.size()));
        if (o.contains(key))
            keys.push_back(key);
    }
    for (auto it = o.constBegin(); it != o.constEnd(); ++it) // anything else, in key order
        if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
            keys.push_back(it.key());
    return keys;
}

constexpr int kIndentStep = 2;
constexpr std::size_t kLineWidth = 100;

// Writes v with all of it on one line.
void writeInline(std::string &out, const QJsonValue &v, std::string_view parentKey)
{
    switch (v.type()) {
    case QJsonValue::Null:
    case QJsonValue::Undefined: out += "null"; return;
    case QJsonValue::Bool: out += v.toBool() ? "true" : "false"; return;
    case QJsonValue::Double: out += jsonNumber(v.toDouble()); return;
    case QJsonValue::String: out += jsonQuoted(v.toString().toStdString()); return;
    case QJsonValue::Array: {
        const QJsonArray a = v.toArray();
        out += "[";
        for (qsizetype i = 0; i < a.size(); ++i) {
            out += i ? ", " : "";
            writeInline(out, a.at(i), parentKey);
        }
        out += "]";
        return;
    }
    case QJsonValue::Object: {
        const QJsonObject o = v.toObject();
        if (o.isEmpty()) {
            out += "{}";
            return;
        }
        const std::vector<QString> keys = orderedKeys(o, parentKey);
        out += "{ ";
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const std::string key = keys[i].toStdString();
            out += (i ? ", " : "") + jsonQuoted(key) + ": ";
            writeInline(out, o.value(keys[i]), key);
        }
        out += " }";
        return;
    }
    }
}

// Writes v indented by indent, starting at column (where the value begins on its line): scalars
// and arrays of scalars on one line, as are objects of such members that fit in kLineWidth.
void writeValue(std::string &out, const QJsonValue &v, int indent, std::size_t column, std::string_view parentKey)
{
    std::string line;
    writeInline(line, v, parentKey);
    const bool flatObject = v.isObject() && [&] {
        const QJsonObject o = v.toObject();
        return std::all_of(o.begin(), o.end(), [](const QJsonValue &m) { return isFlat(m); });
    }();
    if (isFlat(v) || (flatObject && column + line.size() + 1 <= kLineWidth)) {
        out += line;
        return;
    }
    const auto pad = [&](int n) { out.append(static_cast<std::size_t>(n), ' '); };
    if (v.isArray()) {
        const QJsonArray a = v.toArray();
        out += "[\n";
        for (qsizetype i = 0; i < a.size(); ++i) {
            pad(indent + kIndentStep);
            writeValue(out, a.at(i), indent + kIndentStep, static_cast<std::size_t>(indent + kIndentStep), parentKey);
            out += i + 1 < a.size() ? ",\n" : "\n";
        }
        pad(indent);
        out += "]";
        return;
    }
    const QJsonObject o = v.toObject();
    const std::vector<QString> keys = orderedKeys(o, parentKey);
    out += "{\n";
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const std::string key = keys[i].toStdString();
        const std::string prefix = jsonQuoted(key) + ": ";
        pad(indent + kIndentStep);
        out += prefix;
        writeValue(out, o.value(keys[i]), indent + kIndentStep,
                   static_cast<std::size_t>(indent + kIndentStep) + prefix.size(), key);
        out += i + 1 < keys.size() ? ",\n" : "\n";
    }
    pad(indent);
    out += "}";
}

QJsonArray toArray(const Vec2 &v) { return {v.x(), v.y()}; }
QJsonArray toArray(const Vec4 &v) { return {v(0), v(1), v(2), v(3)}; }

QJsonValue toJson(const InitialEstimate &e)
{
    switch (e.kind) {
    case InitialEstimateKind::Truth: return QStringLiteral("truth");
    case InitialEstimateKind::Perturbed: return QStringLiteral("perturbed");
    case InitialEstimateKind::Explicit: break;
    }
    return toArray(e.value);
}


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
        return kTopKeys;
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

} // namespace

// ---------------------------------------------------------------------------------------------

ScenarioLoadResult parseScenario(const QByteArray &json, const std::string &sourceName,
                                 const std::vector<std::string> &overrides)
{
    ScenarioLoadResult result;
    const LineIndex lines(json);

    // 1. The strict pre-scan: syntax, numbers out of range, duplicate keys.
    QByteArray patched = json; // shares json's bytes until the scan patches a value
    JsonScanner scan(json, &patched, checkedKeys);
    if (!scan.run()) {
        const auto [line, column] = lines.at(scan.errorOffset);
        result.errors.push_back({sourceName + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                                     scan.errorMessage,
                                 {},
                                 line});
        return result;
    }
    std::vector<ScenarioError> scanErrors;
    std::vector<std::string> reportedPaths;
    for (const BadNumber &bad : scan.badNumbers) {
        const auto [line, column] = lines.at(bad.offset);
        scanErrors.push_back({sourceName + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                                  (bad.path.empty() ? std::string() : bad.path + ": ") +
                                  "number out of range of a double (got " + bad.token + ")",
                              bad.path, line});
        reportedPaths.push_back(bad.path); // the scan patched it: the validator sees null there
    }
    for (const DuplicateKey &dup : scan.duplicates) {
        const auto [line, column] = lines.at(dup.offset);
        scanErrors.push_back({sourceName + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                                  dup.path + ": duplicate key (first at line " +
                                  std::to_string(lines.at(dup.firstOffset).first) + ")",
                              dup.path, line});
    }
    std::stable_sort(scanErrors.begin(), scanErrors.end(),
                     [](const ScenarioError &a, const ScenarioError &b) { return a.line < b.line; });

    if (const qsizetype rootAt = scan.rootOffset; json.at(rootAt) != '{') {
        const auto [line, column] = lines.at(rootAt);
        result.errors.push_back({sourceName + ":" + std::to_string(line) + ":" + std::to_string(column) +
                                     ": a scenario must be a JSON object { ... }",
                                 {},
                                 line});
        return result;
    }

    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(patched, &parseError);
    if (parseError.error != QJsonParseError::NoError) { // the pre-scan should have caught it
        const auto [line, column] = lines.at(std::max(0, parseError.offset - 1));
        result.errors.push_back({sourceName + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                                     parseError.errorString().toStdString(),
                                 {},
                                 line});
        return result;
    }
    result.errors = std::move(scanErrors);

    // 2. Overrides, in order (a later one wins).
    QJsonValue root = doc.object();
    std::vector<AppliedOverride> applied;
    std::vector<ScenarioError> overrideErrors;
    for (const std::string &text : overrides) {
        const std::string prefix = "--set " + truncated(text) + ": "; // a long one shortened
        const auto eq = text.find('=');
        if (eq == std::string::npos) {
            overrideErrors.push_back(plainError(prefix + "expected KEY=VALUE, e.g. policy.standoff_m=2000"));
            continue;
        }
        const std::string key = text.substr(0, eq);
        std::vector<PathSegment> segs;
        std::string error;
        if (!parseKeyPath(key, segs, error)) {
            overrideErrors.push_back(plainError(prefix + error));
            continue;
        }
        QJsonValue value;
        if (!parseOverrideValue(text.substr(eq + 1), value, error)) {
            overrideErrors.push_back(plainError(prefix + error));
            continue;
        }
        QJsonValue candidate = root;
        std::string created;
        std::string normalised;
        if (!assignPath(candidate, segs, 0, value, std::string(), created, normalised, error)) {
            overrideErrors.push_back(plainError(prefix + error));
            continue;
        }
        root = candidate;
        applied.push_back({text, created.empty() ? normalised : created});
    }

    // 3. Validation.
    ScenarioReader reader;
    Scenario scenario = reader.read(root.toObject(), stemOf(sourceName));

    std::vector<ScenarioError> fileErrors;
    std::vector<ScenarioError> setErrors;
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
    for (auto *list : {&fileErrors, &overrideErrors, &setErrors})
        result.errors.insert(result.errors.end(), list->begin(), list->end());
    if (const std::size_t unlisted = scan.unlisted + reader.unlisted; unlisted > 0)
        result.errors.push_back(plainError(sourceName + ": " + std::to_string(unlisted) + " more error" +
                                           (unlisted == 1 ? "" : "s") + " not listed"));

    if (result.errors.empty())
        result.scenario = std::move(scenario);
    return result;
}

ScenarioLoadResult loadScenarioFile(const std::string &path, const std::vector<std::string> &overrides)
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
    return parseScenario(bytes, path, overrides);
}

std::vector<ScenarioError> validateScenario(const Scenario &scenario)
{
    return parseScenario(serializeScenario(scenario), "scenario").errors;
}

QJsonObject scenarioToJson(const Scenario &s)
{
    QJsonArray transmitters;
    for (const Transmitter &t : s.transmitters)
        transmitters.append(QJsonObject{
            {"name", qs(t.name)},
            {"position_m", toArray(t.positionM)},
            {"velocity_mps", toArray(t.velocityMps)},
            {"avg_power_w", t.avgPowerW},
            {"carrier_hz", t.carrierHz},
            {"gain_db", t.gainDb},
            {"pulses", t.pulses},
            {"ipp_s", t.ippS},
            {"pulse_alpha_per_s", t.pulseAlphaPerS},
            {"losses_db", t.lossesDb},
        });
    QJsonArray receivers;
    for (const Receiver &r : s.receivers)
        receivers.append(QJsonObject{
            {"name", qs(r.name)},
            {"position_m", toArray(r.positionM)},
            {"heading_deg", r.headingDeg},
            {"speed_mps", r.speedMps},
            {"max_turn_deg_per_step", r.maxTurnDegPerStep},
            {"gain_db", r.gainDb},
            {"noise_figure_db", r.noiseFigureDb},
            {"mobile", r.mobile},
        });
    QJsonArray targets;
    for (const Target &t : s.targets) {
        QJsonObject o{
            {"name", qs(t.name)},
            {"position_m", toArray(t.positionM)},
            {"speed_mps", t.speedMps},
            {"heading_deg", t.headingDeg},
            {"rcs_m2", t.rcsM2},
            {"process_noise", toArray(t.processNoise)},
            {"weight", t.weight},
        };
        if (t.initialEstimate) // absent: the filter's initial_estimate applies
            o.insert("initial_estimate", toJson(*t.initialEstimate));
        targets.append(o);
    }
    const char *solver = s.policy.solver == SolverKind::Grid          ? "grid"
                         : s.policy.solver == SolverKind::QuasiNewton ? "quasi-newton"
                                                                      : "auto";
    return QJsonObject{
        {"format", QString::fromLatin1(kFormat.data(), static_cast<qsizetype>(kFormat.size()))},
        {"version", kVersion},
        {"name", qs(s.name)},
        {"description", qs(s.description)},
        {"seed", static_cast<qint64>(s.seed)},
        {"time", QJsonObject{{"step_s", s.time.stepS}, {"duration_s", s.time.durationS}}},
        {"environment", QJsonObject{{"noise_temperature_k", s.noiseTemperatureK}}},
        {"measurement", QJsonObject{{"kind", s.measurement.kind == MeasurementKind::Tdoa ? "tdoa" : "delay"},
                                    {"noise", s.measurement.noise},
                                    {"floor_delay_s", s.measurement.floorDelayS},
                                    {"floor_doppler_hz", s.measurement.floorDopplerHz}}},
        {"transmitters", transmitters},
        {"receivers", receivers},
        {"targets", targets},
        {"filter", QJsonObject{{"process_noise", toArray(s.filter.processNoise)},
                               {"initial_covariance", toArray(s.filter.initialCovariance)},
                               {"initial_estimate", toJson(s.filter.initialEstimate)}}},
        {"policy", QJsonObject{{"name", qs(s.policy.name)},
                               {"ecm_weights", toArray(s.policy.ecmWeights)},
                               {"solver", solver},
                               {"grid_points", s.policy.gridPoints},
                               {"mia_samples", s.policy.miaSamples > 0 ? QJsonValue(s.policy.miaSamples)
                                                                       : QJsonValue(QStringLiteral("auto"))},
                               {"standoff_m", s.policy.standoffM},
                               {"horizon_steps", s.policy.horizonSteps}}},
        {"metrics", QJsonObject{{"divergence_m", s.divergenceM}}},
    };
}

QByteArray serializeScenario(const Scenario &scenario)
{
    std::string out;
    writeValue(out, scenarioToJson(scenario), 0, 0, std::string_view());
    out += "\n";
    return QByteArray::fromStdString(out);
}

bool saveScenarioFile(const Scenario &scenario, const std::string &path, std::string *error)
{
    QSaveFile file(qs(path));
    const QByteArray bytes = serializeScenario(scenario);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        if (error)
            *error = path + ": cannot write the scenario file: " + file.errorString().toStdString();
        return false;
    }
    return true;
}

} // namespace msts
