#pragma once
// Building the rows of tidy CSV output (FORMATS.md): fields quoted as RFC 4180 asks, numbers in
// their shortest round-trip form, a number that is not finite as an empty cell. Shared by the
// run writer and the Monte Carlo writer.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace msts {

// text as one CSV field: quoted, with its quotes doubled, when it holds a comma, a quote or a
// line break.
inline std::string csvField(const std::string &text)
{
    if (text.find_first_of(",\"\r\n") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"')
            quoted += '"';
        quoted += c;
    }
    quoted += '"';
    return quoted;
}

// Appends one row to `out`, field by field.
class CsvRow {
public:
    enum class NonFinite {
        Empty, // an empty cell, as in every output a user reads
        Exact, // as std::to_chars writes it ("inf", "nan"): the shard files, which must round-trip
    };
    // emptied (optional) counts the numbers written as empty cells.
    explicit CsvRow(std::string &out, std::int64_t *emptied = nullptr, NonFinite nonFinite = NonFinite::Empty)
        : m_out(out), m_emptied(emptied), m_nonFinite(nonFinite)
    {
    }

    CsvRow &integer(long long value)
    {
        separate();
        char text[24];
        const auto result = std::to_chars(text, text + sizeof text, value);
        m_out.append(text, static_cast<std::size_t>(result.ptr - text));
        return *this;
    }
    CsvRow &number(double value)
    {
        separate();
        if (!std::isfinite(value) && m_nonFinite == NonFinite::Empty) {
            if (m_emptied)
                ++*m_emptied;
            return *this;
        }
        char text[32];
        const auto result = std::to_chars(text, text + sizeof text, value);
        m_out.append(text, static_cast<std::size_t>(result.ptr - text));
        return *this;
    }
    CsvRow &field(const std::string &csvText) // already quoted as needed (csvField)
    {
        separate();
        m_out += csvText;
        return *this;
    }
    CsvRow &empty(int cells = 1)
    {
        for (int c = 0; c < cells; ++c)
            separate();
        return *this;
    }
    void end() { m_out += '\n'; }

private:
    void separate()
    {
        if (!m_first)
            m_out += ',';
        m_first = false;
    }
    std::string &m_out;
    std::int64_t *m_emptied;
    NonFinite m_nonFinite;
    bool m_first = true;
};

} // namespace msts
