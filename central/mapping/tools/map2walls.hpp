// pecman-map2walls as a function (so tests can run it without a process).
#pragma once

#include <iosfwd>

namespace pecman::mapping::tools {

/// Runs the CLI: argv[0] is the program name. Prints the summary to `out` and
/// errors to `err`. Exit status: 0 ok, 2 bad input (options or map), 1 cannot
/// write an output file.
int map2wallsMain(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace pecman::mapping::tools
