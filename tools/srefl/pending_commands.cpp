// Commands not built yet: they say so (exit 1) rather than pretend.
#include "cli.hpp"

namespace srefl::cli {

int view_command(Args) { throw std::runtime_error("view is not implemented yet"); }

}  // namespace srefl::cli
