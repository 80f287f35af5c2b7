// The reference cases of --self-check: those of the golden tests (tests/render/golden_cases.txt,
// "NAME: ARGS" a line), and the stages of each (the scene, each effect of its chain in order,
// then the overlay), each with the reference picture it is compared with.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace crystals {

struct ReferenceCase {
    std::string name;
    std::vector<std::string> args;  // crystals options, after --headless --size 320x180
};

// Throws crystals::Error naming `label` and the line for a line that is not "NAME: ARGS".
std::vector<ReferenceCase> parseReferenceCases(std::string_view text, const std::string& label);

struct Stage {
    std::string name;               // "scene", an effect's name, "overlay"
    std::vector<std::string> args;  // the case's, the chain cut after this stage, no overlay
    std::string reference;  // the entry: "goldens/CASE.png" or "goldens/stages/CASE.STAGE.png"
};

// The stages of `c` in drawing order; the last is the case itself. A stage whose arguments are
// those of another case has that case's golden as its reference, else
// goldens/stages/CASE.STAGE.png.
std::vector<Stage> stagesOf(const ReferenceCase& c, const std::vector<ReferenceCase>& all);

// "goldens/NAME.png".
std::string goldenEntry(const std::string& caseName);

}  // namespace crystals
