// Subcommands of the hollow CLI: each registers its flags on the app and returns the action to run.
#pragma once
#include <functional>

#include <CLI/CLI.hpp>

namespace hollow {

using Action = std::function<int()>;

Action addRenderCommand(CLI::App& app);
Action addDevicesCommand(CLI::App& app);
Action addThroughputCommand(CLI::App& app);
Action addPrecomputeCommand(CLI::App& app);
Action addSkeletonCommand(CLI::App& app);

}  // namespace hollow
