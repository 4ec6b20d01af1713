#include <cstdio>

#include "app/commands/commands.h"
#include "vk/context.h"

namespace hollow {

Action addDevicesCommand(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("devices", "List Vulkan devices, their limits and whether Hollow can use them");
    auto validate = std::make_shared<bool>(false);
    cmd->add_flag("--validate", *validate, "Enable the Khronos validation layer");
    return [validate]() {
        std::vector<vk::DeviceInfo> devices = vk::listDevices(*validate);
        if (devices.empty()) {
            std::printf("no Vulkan devices found (Debian: mesa-vulkan-drivers provides lavapipe)\n");
            return 1;
        }
        for (const vk::DeviceInfo& d : devices) {
            std::printf("[%u] %s (%s, Vulkan %u.%u, maxStorageBufferRange %llu MiB): %s\n", d.index, d.name.c_str(),
                        d.type.c_str(), VK_API_VERSION_MAJOR(d.apiVersion), VK_API_VERSION_MINOR(d.apiVersion),
                        static_cast<unsigned long long>(d.maxStorageBufferRange >> 20),
                        d.suitable ? "usable" : ("not usable: " + d.rejection).c_str());
        }
        return 0;
    };
}

}  // namespace hollow
