// crystals' side of the command line: its table's row type, over the table machinery every
// program shares (core/command_line.hpp). The rows of `crystals` are in options.cpp; adding an
// option is adding one row.
#pragma once

#include <span>

#include "core/command_line.hpp"

namespace crystals {

struct Options;

using OptionSpec = OptionRow<Options>;

// Parses `args` (argv without argv[0]) into `options`. Throws UsageError.
void parseWithTable(std::span<const OptionSpec> table, std::span<const char* const> args,
                    Options& options);

}  // namespace crystals
