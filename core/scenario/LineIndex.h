#pragma once
// Byte offsets of a text to LINE:COL (columns count characters, 1-based), for messages.
#include <QByteArray>

#include <algorithm>
#include <utility>
#include <vector>

namespace msts::scenariofile {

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

} // namespace msts::scenariofile
