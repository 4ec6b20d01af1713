// hollow: argument parsing and dispatch to the subcommands; every error ends with a message and a
// non-zero exit code.
#include <cstdio>
#include <exception>
#include <vector>

#include "app/commands/commands.h"
#include "scene/error.h"
#include "vk/check.h"

int main(int argc, char** argv) {
    CLI::App app{"Hollow: a Vulkan compute path tracer guided by the skeleton of the empty space"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "hollow 0.1.0");
    // Each subcommand registers itself on the app and returns what runs when it is the one given.
    std::vector<hollow::Action> actions = {
        hollow::addRenderCommand(app),     hollow::addDevicesCommand(app),  hollow::addThroughputCommand(app),
        hollow::addPrecomputeCommand(app), hollow::addSkeletonCommand(app), hollow::addBenchCommand(app),
        hollow::addMergeCommand(app),     hollow::addCompareCommand(app)};
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version exit 0; any usage error exits 2, like other Unix tools.
        return app.exit(e) == 0 ? 0 : 2;
    }
    try {
        std::vector<CLI::App*> commands = app.get_subcommands({});
        for (std::size_t i = 0; i < commands.size(); ++i) {
            if (commands[i]->parsed()) {
                return actions[i]();
            }
        }
        return 2;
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
