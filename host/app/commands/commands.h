// Subcommands of the hollow CLI: each registers its flags on the app and returns the action to run.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace hollow {

using Action = std::function<int()>;

Action addRenderCommand(CLI::App& app);
Action addDevicesCommand(CLI::App& app);
Action addThroughputCommand(CLI::App& app);
Action addPrecomputeCommand(CLI::App& app);
Action addSkeletonCommand(CLI::App& app);
Action addBenchCommand(CLI::App& app);
Action addMergeCommand(CLI::App& app);
Action addCompareCommand(CLI::App& app);

struct SkeletonPrecompute;
// Warns on stderr where the camera is not in the void the light reaches (SkeletonPrecompute::cameraCutOff):
// the skeleton then leads nowhere near what the camera sees. gridFlag: the command's grid flag.
void warnIfCameraCutOff(const SkeletonPrecompute& skeleton, const char* gridFlag);

// "WIDTHxHEIGHT" (each 1..16384), for --res; throws std::runtime_error naming the flag.
void parseResolution(const std::string& text, std::uint32_t& width, std::uint32_t& height);

}  // namespace hollow
