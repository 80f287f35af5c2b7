#include "files/frame_pattern.hpp"

#include <algorithm>
#include <cctype>

namespace files {
namespace {

// Where the conversion of a frame pattern lies; a valid --out has at most one.
struct Conversion {
    size_t begin = 0, end = 0;  // [begin, end) covers "%...d"
    bool leftAlign = false, zeroPad = false, plus = false, space = false;
    int width = 0, precision = -1;
    char type = 'd';  // d, i or u
};

// Scans `out` for % uses. Returns the number of integer conversions found (first one in `conv`),
// or -1 for any other % use (a text that is not a valid name or pattern).
int scanPattern(std::string_view out, Conversion& conv) {
    int count = 0;
    for (size_t i = 0; i < out.size(); ++i) {
        if (out[i] != '%') continue;
        if (i + 1 < out.size() && out[i + 1] == '%') {
            ++i;
            continue;
        }
        Conversion c;
        c.begin = i;
        size_t j = i + 1;
        for (; j < out.size() && std::string_view("-0+ ").find(out[j]) != std::string_view::npos;
             ++j) {
            c.leftAlign |= out[j] == '-';
            c.zeroPad |= out[j] == '0';
            c.plus |= out[j] == '+';
            c.space |= out[j] == ' ';
        }
        size_t digits = 0;
        for (; j < out.size() && out[j] >= '0' && out[j] <= '9' && digits < 3; ++j, ++digits)
            c.width = c.width * 10 + (out[j] - '0');
        if (j < out.size() && out[j] == '.') {
            c.precision = 0;
            digits = 0;
            for (++j; j < out.size() && out[j] >= '0' && out[j] <= '9' && digits < 3; ++j, ++digits)
                c.precision = c.precision * 10 + (out[j] - '0');
        }
        if (j >= out.size() || std::string_view("diu").find(out[j]) == std::string_view::npos)
            return -1;
        c.type = out[j];
        c.end = j + 1;
        if (count == 0) conv = c;
        ++count;
        i = j;
    }
    return count;
}

// The frame number as printf writes it for `conv`.
std::string formatFrame(const Conversion& conv, uint32_t frame) {
    std::string digits = std::to_string(frame);
    if (conv.precision >= 0 && digits.size() < static_cast<size_t>(conv.precision))
        digits.insert(0, static_cast<size_t>(conv.precision) - digits.size(), '0');
    if (conv.precision == 0 && frame == 0) digits.clear();  // printf's "%.0d" of 0
    const bool signedType = conv.type != 'u';               // printf ignores + and space for %u
    const std::string sign = !signedType ? "" : conv.plus ? "+" : conv.space ? " " : "";
    const size_t width = static_cast<size_t>(conv.width);
    const size_t length = sign.size() + digits.size();
    if (length >= width || conv.leftAlign) {
        std::string text = sign + digits;
        if (length < width) text.append(width - length, ' ');
        return text;
    }
    if (conv.zeroPad && conv.precision < 0) return sign + std::string(width - length, '0') + digits;
    return std::string(width - length, ' ') + sign + digits;
}

}  // namespace

bool isValidOutput(std::string_view out) {
    Conversion conv;
    const int count = out.empty() ? -1 : scanPattern(out, conv);
    return count == 0 || count == 1;
}

bool isFramePattern(const std::string& out) {
    Conversion conv;
    return scanPattern(out, conv) == 1;
}

std::string framePath(const std::string& out, uint32_t frame) {
    Conversion conv;
    const int count = scanPattern(out, conv);
    std::string path;
    for (size_t i = 0; i < out.size(); ++i) {
        if (count == 1 && i == conv.begin) {
            path += formatFrame(conv, frame);
            i = conv.end - 1;
        } else if (out[i] == '%' && i + 1 < out.size() && out[i + 1] == '%') {
            path += '%';
            ++i;
        } else {
            path += out[i];
        }
    }
    return path;
}

std::string outputExtension(const std::string& out) {
    const size_t dot = out.rfind('.');
    if (dot == std::string::npos || out.find('/', dot) != std::string::npos) return "";
    std::string ext = out.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

bool isVideoPath(const std::string& out) {
    const std::string ext = outputExtension(out);
    return ext == "mp4" || ext == "webm" || ext == "gif";
}

}  // namespace files
