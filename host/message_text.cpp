#include "host/message_text.h"

#include <charconv>
#include <cstdio>

namespace rc {

namespace {

constexpr unsigned char kFirstPrintable = 0x20;
constexpr unsigned char kDelete = 0x7f;
constexpr unsigned char kUtf8C1Lead = 0xc2; // U+0080..U+009F are C2 80..C2 9F
constexpr unsigned char kC1Last = 0x9f;

bool isUtf8Continuation(unsigned char c)
{
    return (c & 0xc0) == 0x80;
}

// The first `limit` bytes of `text`, not splitting a UTF-8 sequence.
std::size_t cutPoint(const std::string& text, std::size_t limit)
{
    if (text.size() <= limit)
        return text.size();
    std::size_t cut = limit;
    while (cut > 0 && isUtf8Continuation(static_cast<unsigned char>(text[cut])))
        --cut;
    return cut;
}

std::string lengthNote(const std::string& text, std::size_t cut)
{
    return cut == text.size() ? "" : "... (" + std::to_string(text.size()) + " bytes)";
}

std::string unicodeEscape(unsigned code)
{
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "\\u%04x", code);
    return buffer;
}

// The first `cut` bytes of `text` with control characters (C0, DEL, C1) escaped, and ",
// \ too where `quotes`.
std::string escaped(const std::string& text, std::size_t cut, bool quotes)
{
    std::string out;
    for (std::size_t i = 0; i < cut; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        const auto next = i + 1 < cut ? static_cast<unsigned char>(text[i + 1]) : 0;
        if (quotes && (c == '"' || c == '\\'))
            out += {'\\', char(c)};
        else if (c == '\n')
            out += "\\n";
        else if (c == '\t')
            out += "\\t";
        else if (c == '\r')
            out += "\\r";
        else if (c < kFirstPrintable || c == kDelete)
            out += unicodeEscape(c);
        else if (c == kUtf8C1Lead && isUtf8Continuation(next) && next <= kC1Last) {
            out += unicodeEscape(next);
            ++i;
        } else
            out += char(c);
    }
    return out;
}

} // namespace

std::string quotedEscaped(const std::string& text, std::size_t limit)
{
    const std::size_t cut = cutPoint(text, limit);
    return '"' + escaped(text, cut, true) + '"' + lengthNote(text, cut);
}

std::string withControlsEscaped(const std::string& text)
{
    const std::size_t cut = cutPoint(text, kMaxLibraryMessageBytes);
    return escaped(text, cut, false) + lengthNote(text, cut);
}

std::string quotedPath(const std::string& path)
{
    return quotedEscaped(path, kMaxEchoedPathBytes);
}

std::string shownPath(const std::string& path)
{
    const std::string quoted = quotedPath(path);
    const bool plain = quoted == '"' + path + '"' && !path.empty() && path.front() != ' ' &&
                       path.back() != ' ';
    return plain ? path : quoted;
}

std::string shortened(const std::string& text)
{
    const std::size_t cut = cutPoint(text, kMaxEchoedBytes);
    return text.substr(0, cut) + lengthNote(text, cut);
}

std::string fullPrecision(double value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

} // namespace rc
