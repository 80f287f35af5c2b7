#include "app/checks/self_check_cases.hpp"

#include <sstream>

#include "core/error.hpp"

namespace crystals {
namespace {

// The case's arguments without --effects and --overlay, and the effects named.
struct Parts {
    std::vector<std::string> rest, effects;
    bool overlay = false;
};

Parts partsOf(const std::vector<std::string>& args) {
    Parts p;
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--overlay") {
            p.overlay = true;
        } else if (args[i] == "--effects" && i + 1 < args.size()) {
            std::stringstream list(args[++i]);
            for (std::string e; std::getline(list, e, ',');) p.effects.push_back(e);
        } else {
            p.rest.push_back(args[i]);
        }
    }
    return p;
}

std::vector<std::string> withChain(const Parts& p, size_t effects, bool overlay) {
    std::vector<std::string> args = p.rest;
    if (effects > 0) {
        std::string list;
        for (size_t i = 0; i < effects; ++i) list += (i ? "," : "") + p.effects[i];
        args.insert(args.end(), {"--effects", list});
    }
    if (overlay) args.push_back("--overlay");
    return args;
}

// The golden of a case drawn by exactly these arguments, or the stage's own entry.
std::string referenceFor(const std::vector<std::string>& args, const std::string& own,
                         const std::vector<ReferenceCase>& all) {
    for (const ReferenceCase& c : all) {
        const Parts p = partsOf(c.args);
        if (withChain(p, p.effects.size(), p.overlay) == args) return goldenEntry(c.name);
    }
    return own;
}

}  // namespace

std::string goldenEntry(const std::string& caseName) {
    return "goldens/" + caseName + ".png";
}

std::vector<ReferenceCase> parseReferenceCases(std::string_view text, const std::string& label) {
    std::vector<ReferenceCase> cases;
    std::istringstream in{std::string(text)};
    int number = 0;
    for (std::string line; std::getline(in, line);) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        const size_t colon = line.find(':');
        if (colon == std::string::npos || colon == 0)
            throw Error(label + ":" + std::to_string(number) + ": expected NAME: ARGS");
        ReferenceCase c{line.substr(0, colon), {}};
        std::istringstream words(line.substr(colon + 1));
        for (std::string w; words >> w;) c.args.push_back(w);
        cases.push_back(std::move(c));
    }
    return cases;
}

std::vector<Stage> stagesOf(const ReferenceCase& c, const std::vector<ReferenceCase>& all) {
    const Parts p = partsOf(c.args);
    std::vector<Stage> stages;
    const auto add = [&](const std::string& name, std::vector<std::string> args) {
        const std::string own = "goldens/stages/" + c.name + "." + name + ".png";
        stages.push_back({name, args, referenceFor(args, own, all)});
    };
    add("scene", withChain(p, 0, false));
    for (size_t i = 0; i < p.effects.size(); ++i) add(p.effects[i], withChain(p, i + 1, false));
    if (p.overlay) add("overlay", withChain(p, p.effects.size(), true));
    stages.back() = {stages.back().name, c.args, goldenEntry(c.name)};  // the case itself
    return stages;
}

}  // namespace crystals
