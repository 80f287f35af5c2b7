#include "app/checks/compare_command.hpp"

#include <cstdio>

#include "app/checks/compare_outputs.hpp"
#include "cli/options.hpp"
#include "core/error.hpp"

namespace crystals {

int runCompare(const Options& o, const Log& log) {
    std::vector<compare::Pair> pairs;
    try {
        pairs = compare::pairsOf(o.compare->expected, o.compare->actual);
    } catch (const Error& e) {
        throw UsageError(std::string("--compare: ") + e.what());
    }
    CompareOutputs outputs(o, o.compare->expected, o.compare->actual);
    for (const compare::Pair& pair : pairs) outputs.add(compare::comparePair(pair, o.judgedBy()));
    outputs.finish(log);
    std::printf("%zu of %zu differ or are missing (tolerance: %s)\n", outputs.failed(),
                outputs.count(), compare::toleranceText(o.judgedBy()).c_str());
    return outputs.failed() == 0 ? 0 : 1;
}

}  // namespace crystals
