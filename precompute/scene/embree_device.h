// Embree device errors as exceptions, for the scene's Embree BVH and the Embree builder alike.
#pragma once
#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>

namespace hollow {

// Throws, naming `what`, where the device has recorded an error.
inline void checkEmbreeDevice(RTCDevice device, const char* what) {
    RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE) {
        throw std::runtime_error(std::string("Embree: ") + what + " failed with error " + std::to_string(int(e)));
    }
}

// A new device with Embree's configuration string `config` (null: its defaults); throws where none is made.
inline RTCDevice newEmbreeDevice(const char* config) {
    RTCDevice device = rtcNewDevice(config);
    if (!device) {
        throw std::runtime_error("Embree: rtcNewDevice failed with error " + std::to_string(int(rtcGetDeviceError(nullptr))));
    }
    return device;
}

}  // namespace hollow
