#pragma once
/// One Embree device for the whole process (creating one costs milliseconds, and every link and body field
/// has a scene of its own). Single-threaded builds ("threads=1": scenes are small, and the callers' threads
/// do the work). Thread-safe.
#include <embree3/rtcore.h>

namespace anthroplan {

/// The process's device, with one reference added for the caller (release it with rtcReleaseDevice).
/// @throws std::runtime_error when Embree cannot create it.
RTCDevice retain_shared_embree_device();

}  // namespace anthroplan
