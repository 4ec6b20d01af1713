// hollow: argument parsing and dispatch to the subcommands; every error ends with a message and a
// non-zero exit code.
#include <cstdio>
#include <exception>

#include "commands/commands.h"
#include "error.h"
#include "vk/check.h"

int main(int argc, char** argv) {
    CLI::App app{"Hollow: a Vulkan compute path tracer guided by the skeleton of the empty space"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "hollow 0.1.0");
    hollow::Action render = hollow::addRenderCommand(app);
    hollow::Action devices = hollow::addDevicesCommand(app);
    hollow::Action throughput = hollow::addThroughputCommand(app);
    hollow::Action precompute = hollow::addPrecomputeCommand(app);
    hollow::Action skeleton = hollow::addSkeletonCommand(app);
    hollow::Action bench = hollow::addBenchCommand(app);
    hollow::Action merge = hollow::addMergeCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version exit 0; any usage error exits 2, like other Unix tools.
        return app.exit(e) == 0 ? 0 : 2;
    }
    try {
        if (app.got_subcommand("render")) {
            return render();
        }
        if (app.got_subcommand("throughput")) {
            return throughput();
        }
        if (app.got_subcommand("precompute")) {
            return precompute();
        }
        if (app.got_subcommand("skeleton")) {
            return skeleton();
        }
        if (app.got_subcommand("bench")) {
            return bench();
        }
        if (app.got_subcommand("merge")) {
            return merge();
        }
        return devices();
    } catch (const hollow::InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    } catch (const hollow::vk::DeviceLimitError& e) {
        std::fprintf(stderr, "error: device limit: %s\n", e.what());
        return 1;
    } catch (const hollow::vk::VulkanError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
