// `gen`: OWL/Turtle files to a C++ header and its digest (codegen/). Only programs that write headers add it.
#pragma once

#include "ezskiros/app/command_line.hpp"

namespace ezs::app {

Subcommand gen_command();

}  // namespace ezs::app
