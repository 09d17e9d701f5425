// raisc limits: every limit on a count or size a user can give
// (core/config/work_limits.hpp), with what it applies to and costs.
#include <iomanip>
#include <iostream>

#include "core/config/work_limits.hpp"
#include "studies/cli/commands.hpp"

namespace raisc::cli {

void add_limits(CLI::App& app, int& /*exit_code*/) {
  CLI::App* cmd = app.add_subcommand(
      "limits",
      "Print the limits on counts and sizes (threads, cases, steps, trace rows, swarm, file sizes, ...)\n"
      "that every command checks when it loads its input, as CSV: limit, value, applies to, cost.");
  cmd->callback([] {
    std::cout << std::setprecision(12) << "limit,value,applies_to,cost_per_unit\n";
    for (const auto& l : work_limits())
      std::cout << '"' << l.name << "\"," << l.value << ",\"" << l.applies << "\",\"" << l.cost << "\"\n";
  });
}

}  // namespace raisc::cli
