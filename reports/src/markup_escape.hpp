#pragma once
// Text for XML and HTML markup (the junit and html renderers).

#include <string>
#include <string_view>

namespace ocpaudit {

/// @p text escaped for an XML or HTML attribute or text node (& < > " ' and
/// the line breaks and tab as character references); characters XML 1.0 cannot
/// hold (controls other than tab, newline, carriage return) become '?'.
inline std::string xml_escaped(std::string_view text)
{
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        case '\n': out += "&#10;"; break;
        case '\r': out += "&#13;"; break;
        case '\t': out += "&#9;"; break;
        default: out += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
        }
    }
    return out;
}

} // namespace ocpaudit
