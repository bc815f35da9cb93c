#include "model/strict_xml.h"

#include "model/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

namespace catapult {
namespace {

int lineAt(const std::string& text, std::size_t pos) {
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

[[noreturn]] void fail(const std::string& file, const std::string& text, std::size_t pos, const std::string& what) {
    throw InputError(file, lineAt(text, pos), what);
}

// The position of the first byte that is not part of a well-formed UTF-8
// sequence (no overlong forms, no surrogates, nothing above U+10FFFF), or npos.
std::size_t firstBadUtf8(const std::string& text) {
    const std::size_t n = text.size();
    std::size_t i = 0;
    while (i < n) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            ++i;
            continue;
        }
        int length = 0;
        unsigned int code = 0, least = 0;
        if ((c & 0xE0) == 0xC0) {
            length = 2, code = c & 0x1F, least = 0x80;
        } else if ((c & 0xF0) == 0xE0) {
            length = 3, code = c & 0x0F, least = 0x800;
        } else if ((c & 0xF8) == 0xF0) {
            length = 4, code = c & 0x07, least = 0x10000;
        } else {
            return i;
        }
        if (i + length > n) return i;
        for (int k = 1; k < length; ++k) {
            const unsigned char d = static_cast<unsigned char>(text[i + k]);
            if ((d & 0xC0) != 0x80) return i;
            code = (code << 6) | (d & 0x3F);
        }
        if (code < least || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
        i += length;
    }
    return std::string::npos;
}

bool startsWith(const std::string& text, std::size_t pos, std::string_view s) { return text.compare(pos, s.size(), s) == 0; }

// '&' at pos starts &amp; &lt; &gt; &quot; &apos; &#digits; or &#xhex;.
bool isReference(const std::string& text, std::size_t pos) {
    for (std::string_view name : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
        if (startsWith(text, pos, name)) return true;
    std::size_t k = pos + 1;
    if (k >= text.size() || text[k] != '#') return false;
    ++k;
    const bool hex = k < text.size() && text[k] == 'x';
    if (hex) ++k;
    const std::size_t digits = k;
    while (k < text.size() && (hex ? std::isxdigit(static_cast<unsigned char>(text[k]))
                                   : std::isdigit(static_cast<unsigned char>(text[k]))))
        ++k;
    return k > digits && k < text.size() && text[k] == ';';
}

constexpr const char* kBadReference =
    "'&' begins no reference (XML knows &amp; &lt; &gt; &quot; &apos; &#N; &#xN;): write &amp; for a '&'";

}  // namespace

void requireStrictXml(const std::string& text, const std::string& file) {
    const std::size_t n = text.size();
    const std::size_t start = startsWith(text, 0, "\xEF\xBB\xBF") ? 3 : 0;  // a UTF-8 byte order mark
    const std::size_t first = text.find_first_not_of(" \t\r\n", start);
    if (first == std::string::npos) return;  // empty: the parser says so
    const std::size_t nul = text.find('\0');
    if (text[first] != '<' || nul != std::string::npos) {
        fail(file, text, nul != std::string::npos ? std::min(nul, first) : first,
             "not an XML file (it does not begin with '<'" +
                 std::string(nul != std::string::npos ? " and holds NUL bytes: binary data" : "") +
                 "); a model or study file is XML text beginning <?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    }
    if (const std::size_t bad = firstBadUtf8(text); bad != std::string::npos) {
        fail(file, text, bad,
             fmt::format("the file is not UTF-8 (byte 0x{:02X} begins no UTF-8 character): save it as UTF-8, the "
                         "only encoding the readers take",
                         static_cast<unsigned char>(text[bad])));
    }
    for (std::size_t i = 0; i < n; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
            fail(file, text, i,
                 fmt::format("character U+{:04X} is not allowed in XML (below U+0020 only tab, line feed and "
                             "carriage return are)",
                             c));
        }
    }

    std::size_t i = first;
    while (i < n) {
        const char c = text[i];
        if (c == '&') {
            if (!isReference(text, i)) fail(file, text, i, kBadReference);
            ++i;
            continue;
        }
        if (c != '<') {
            ++i;
            continue;
        }
        if (startsWith(text, i, "<!--")) {
            const std::size_t end = text.find("-->", i + 4);
            if (end == std::string::npos) return;  // unclosed: the parser says so
            const std::size_t dd = text.find("--", i + 4);
            if (dd < end) {
                fail(file, text, dd,
                     "a comment holds \"--\", which XML forbids inside <!-- -->: write it otherwise (e.g. an "
                     "option's name without its dashes, or '- -')");
            }
            if (end > i + 4 && text[end - 1] == '-')
                fail(file, text, end - 1, "a comment ends in '-' (\"--->\"), which XML forbids: put a space before -->");
            i = end + 3;
        } else if (startsWith(text, i, "<![CDATA[")) {
            const std::size_t end = text.find("]]>", i + 9);
            if (end == std::string::npos) return;
            i = end + 3;
        } else if (startsWith(text, i, "<?")) {
            std::size_t k = i + 2;
            while (k < n && !std::isspace(static_cast<unsigned char>(text[k])) && text[k] != '?') ++k;
            std::string target = text.substr(i + 2, k - i - 2);
            std::transform(target.begin(), target.end(), target.begin(),
                           [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
            const std::size_t end = text.find("?>", i + 2);
            if (end == std::string::npos) return;
            if (target == "xml") {
                if (i != start) {
                    fail(file, text, i,
                         "the <?xml ...?> declaration must be the file's very first characters (nothing before "
                         "it, not even a blank line)");
                }
                const std::string declaration = text.substr(i, end - i);
                const std::size_t e = declaration.find("encoding");
                if (e != std::string::npos) {
                    const std::size_t q = declaration.find_first_of("\"'", e);
                    const std::size_t q2 = q == std::string::npos ? q : declaration.find(declaration[q], q + 1);
                    if (q2 != std::string::npos) {
                        std::string enc = declaration.substr(q + 1, q2 - q - 1);
                        std::transform(enc.begin(), enc.end(), enc.begin(),
                                       [](unsigned char ch) { return static_cast<char>(std::toupper(ch)); });
                        if (enc != "UTF-8" && enc != "UTF8") {
                            fail(file, text, i,
                                 "encoding \"" + declaration.substr(q + 1, q2 - q - 1) +
                                     "\": the readers take UTF-8 only (save the file as UTF-8 and declare "
                                     "encoding=\"UTF-8\")");
                        }
                    }
                }
            }
            i = end + 2;
        } else if (startsWith(text, i, "<!")) {  // DOCTYPE, with an optional [internal subset]
            std::size_t k = i + 2;
            int depth = 0;
            for (; k < n; ++k) {
                if (text[k] == '[') ++depth;
                else if (text[k] == ']') --depth;
                else if (text[k] == '>' && depth <= 0) break;
            }
            i = k + 1;
        } else {  // a start or end tag: its quoted attribute values
            std::size_t k = i + 1, opened = 0;
            char quote = 0;
            for (; k < n; ++k) {
                const char ch = text[k];
                if (quote) {
                    if (ch == quote) {
                        quote = 0;
                    } else if (ch == '<') {
                        const int here = lineAt(text, k), from = lineAt(text, opened);
                        fail(file, text, opened,
                             here == from ? std::string("an unescaped '<' inside an attribute value: write &lt;")
                                          : fmt::format("the attribute value opened here holds a '<' at line {}: "
                                                        "its closing quote is missing (or write &lt;)",
                                                        here));
                    } else if (ch == '&' && !isReference(text, k)) {
                        fail(file, text, k, kBadReference);
                    }
                } else if (ch == '"' || ch == '\'') {
                    quote = ch;
                    opened = k;
                } else if (ch == '>') {
                    break;
                }
            }
            i = k + 1;
        }
    }
}

std::string readXmlFile(const std::string& path, const std::string& what) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
        throw InputError(path, 0, "the " + what + " is not a regular file (a folder or a device)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open the " + what);
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path, 0, "cannot read the " + what);
    return text.str();
}

std::string readStrictXmlFile(const std::string& path, const std::string& what) {
    std::string s = readXmlFile(path, what);
    requireStrictXml(s, path);
    return s;
}

}  // namespace catapult
