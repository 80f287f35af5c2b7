#include "glsl/interface_check.hpp"

#include <map>

#include "glsl/program.hpp"

namespace glsl::detail {

void checkInterfaces(const ModuleInterface& vs, const ModuleInterface& fs,
                     const StagePaths& paths) {
    std::vector<std::string> errors;
    std::map<std::string, uint32_t> written;
    for (const InterfaceVariable& out : vs.outputs) {
        if (!out.hasLocation) {
            errors.push_back(paths.vertex + ": internal error: output '" + out.name +
                             "' has no location");
            continue;
        }
        written[out.name] = out.location;
    }
    for (const InterfaceVariable& in : fs.inputs) {
        const auto w = written.find(in.name);
        if (w == written.end()) {
            errors.push_back(paths.both() + ": fragment input '" + in.name +
                             "' is not written by the vertex shader");
        } else if (!in.hasLocation || in.location != w->second) {
            errors.push_back(paths.both() + ": internal error: varying '" + in.name +
                             "' has different locations in the two stages");
        }
    }
    if (fs.outputs.size() > 1) {
        std::string names;
        for (const InterfaceVariable& out : fs.outputs)
            names += (names.empty() ? "'" : ", '") + out.name + "'";
        errors.push_back(paths.fragment + ": " + std::to_string(fs.outputs.size()) +
                         " fragment outputs (" + names + "); exactly one is supported");
    } else if (fs.outputs.size() == 1 &&
               (!fs.outputs[0].hasLocation || fs.outputs[0].location != 0)) {
        errors.push_back(paths.fragment + ": fragment output '" + fs.outputs[0].name +
                         "' must be at location 0");
    }
    if (!errors.empty()) throw CompileError(errors);
}

}  // namespace glsl::detail
