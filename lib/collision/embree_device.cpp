#include "collision/embree_device.h"

#include <stdexcept>

namespace anthroplan {

RTCDevice retain_shared_embree_device() {
  // Created on first use and kept for the process's life (its own reference is never released: scenes
  // released during static destruction would otherwise outlive it).
  static const RTCDevice device = rtcNewDevice("threads=1");
  if (!device) throw std::runtime_error("Embree: cannot create a device");
  rtcRetainDevice(device);
  return device;
}

}  // namespace anthroplan
