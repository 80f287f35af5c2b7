#include "doc_examples.hpp"

#include <optional>

namespace crystals::docs {
namespace {

std::string_view trimmed(std::string_view s) {
    const size_t first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    const size_t last = s.find_last_not_of(" \t\r");
    return s.substr(first, last - first + 1);
}

std::vector<std::string_view> linesOf(std::string_view text) {
    std::vector<std::string_view> lines;
    while (!text.empty()) {
        const size_t end = text.find('\n');
        lines.push_back(text.substr(0, end));
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + 1);
    }
    return lines;
}

struct Fence {
    char mark;
    size_t length;
    std::string_view info;
};

// A CommonMark code fence: up to 3 spaces, then 3 or more backticks or tildes.
std::optional<Fence> fenceOf(std::string_view line) {
    size_t indent = 0;
    while (indent < line.size() && indent < 4 && line[indent] == ' ') ++indent;
    if (indent > 3 || indent == line.size()) return std::nullopt;
    const char mark = line[indent];
    if (mark != '`' && mark != '~') return std::nullopt;
    size_t end = indent;
    while (end < line.size() && line[end] == mark) ++end;
    if (end - indent < 3) return std::nullopt;
    return Fence{mark, end - indent, trimmed(line.substr(end))};
}

bool closes(const Fence& open, std::string_view line) {
    const std::optional<Fence> f = fenceOf(line);
    return f && f->mark == open.mark && f->length >= open.length && f->info.empty();
}

std::string languageOf(std::string_view info) {
    const size_t end = info.find_first_of(" \t{");
    return std::string(info.substr(0, end));
}

// A line `# not run by the tests: REASON` or `# run by tests/FOLDER: WHAT` (which the test
// also reports as not run, its reason the whole line): true when `line` is one.
bool readMarker(Block& block, std::string_view line, int lineNumber,
                std::vector<std::string>& problems) {
    if (line.starts_with(kRunByMarker)) {
        block.skipReason = std::string(line.substr(2));
        const std::string_view folder = line.substr(kRunByMarker.find("tests/"));
        block.runBy = std::string(folder.substr(0, folder.find_first_of(": \t")));
        return true;
    }
    if (!line.starts_with(kSkipMarker)) return false;
    block.skipReason = std::string(trimmed(line.substr(kSkipMarker.size())));
    if (block.skipReason.empty())
        problems.push_back("line " + std::to_string(lineNumber) + ": \"" +
                           std::string(kSkipMarker) + "\" needs a reason after the colon");
    return true;
}

// The commands of a shell block's lines; `console` ones are the lines after a "$ " prompt.
void readCommands(Block& block, const std::vector<std::string_view>& lines, int firstLine,
                  std::vector<std::string>& problems) {
    const bool console = block.language == "console";
    Command* open = nullptr;  // a command whose last line ended with a backslash
    for (size_t i = 0; i < lines.size(); ++i) {
        const std::string_view raw = lines[i];
        const int lineNumber = firstLine + int(i);
        if (open) {
            open->text += "\n";
            open->text += raw;
        } else {
            std::string_view t = trimmed(raw);
            if (console) {
                if (!t.starts_with("$ ")) continue;  // the output shown
                t = trimmed(t.substr(2));
            }
            if (readMarker(block, t, lineNumber, problems)) continue;
            if (t.empty() || t.front() == '#') continue;  // a comment, #!, #SBATCH
            block.commands.push_back({lineNumber, std::string(t)});
            open = &block.commands.back();
        }
        if (!trimmed(raw).ends_with('\\')) open = nullptr;
    }
    if (open)
        problems.push_back("line " + std::to_string(open->line) +
                           ": the command continues (\\) past the end of its block");
}

}  // namespace

bool isShellLanguage(std::string_view language) {
    return language == "sh" || language == "bash" || language == "console";
}

Document parseMarkdown(std::string_view text) {
    Document doc;
    const std::vector<std::string_view> lines = linesOf(text);
    for (size_t i = 0; i < lines.size(); ++i) {
        const std::optional<Fence> open = fenceOf(lines[i]);
        if (!open) continue;
        Block block;
        block.line = int(i) + 1;
        block.language = languageOf(open->info);
        if (block.language.empty())
            doc.problems.push_back("line " + std::to_string(block.line) +
                                   ": a fenced block without a language (sh for commands that "
                                   "are run, text for a synopsis or an output, see "
                                   "tests/docs/README.md)");
        std::vector<std::string_view> body;
        size_t j = i + 1;
        while (j < lines.size() && !closes(*open, lines[j])) body.push_back(lines[j++]);
        if (j == lines.size())
            doc.problems.push_back("line " + std::to_string(block.line) +
                                   ": the fenced block is never closed");
        for (size_t k = 0; k < body.size(); ++k) {
            block.body += body[k];
            block.body += '\n';
            if (!isShellLanguage(block.language))
                readMarker(block, trimmed(body[k]), block.line + 1 + int(k), doc.problems);
        }
        if (isShellLanguage(block.language))
            readCommands(block, body, block.line + 1, doc.problems);
        doc.blocks.push_back(std::move(block));
        i = j;
    }
    return doc;
}

std::string programOf(std::string_view command) {
    std::string_view rest = trimmed(command);
    while (!rest.empty()) {
        const size_t end = rest.find_first_of(" \t\n");
        const std::string_view word = rest.substr(0, end);
        const size_t equals = word.find('=');
        const bool assignment =
            equals != std::string_view::npos && equals > 0 &&
            word.substr(0, equals).find_first_of("\"'$/") == std::string_view::npos;
        if (!assignment) return std::string(word);
        if (end == std::string_view::npos) return {};
        rest = trimmed(rest.substr(end));
    }
    return {};
}

}  // namespace crystals::docs
