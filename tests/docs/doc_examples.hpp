// The command examples of a Markdown document, as tests/docs/README.md defines them: every
// fenced block names its language; the commands of `sh`, `bash` and `console` blocks are the
// examples; a line `# not run by the tests: REASON` in any block marks it as not run, and a
// line `# run by tests/FOLDER: WHAT` as run by that folder's test instead.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace crystals::docs {

struct Command {
    int line = 0;      // of its first line in the document, from 1
    std::string text;  // as written; continuation lines kept with their "\\\n"
};

struct Block {
    int line = 0;                   // of the opening fence
    std::string language;           // the info string's first word
    std::string body;               // the lines between the fences
    std::vector<Command> commands;  // of a shell block (sh, bash, console); empty otherwise
    std::string skipReason;         // from "# not run by the tests: REASON"; empty: run
    std::string runBy;              // "tests/farm" from "# run by tests/farm: ..."; also a skip
};

struct Document {
    std::vector<Block> blocks;
    std::vector<std::string> problems;  // "line N: what is wrong", for the test to report
};

inline constexpr std::string_view kSkipMarker = "# not run by the tests:";
inline constexpr std::string_view kRunByMarker = "# run by tests/";

bool isShellLanguage(std::string_view language);
Document parseMarkdown(std::string_view text);
// The first word of a command, after any leading NAME=value assignments: "parallel" for
// "parallel crystals ...", "scripts/run" for "scripts/run   # ...".
std::string programOf(std::string_view command);

}  // namespace crystals::docs
