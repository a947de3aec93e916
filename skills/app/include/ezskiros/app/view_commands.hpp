// `view` and `plot`: the replay page and the PNG plots of a run record (viewer/).
#pragma once

#include "ezskiros/app/command_line.hpp"

namespace ezs::app {

Subcommand view_command();
Subcommand plot_command();

}  // namespace ezs::app
