// The memory of the machine a run is on, for the checks that refuse a case too big for it.
#pragma once

namespace aspi::core {

/// Physical memory of this machine in bytes, or 0 when the system does not say.
double machine_memory_bytes();

}  // namespace aspi::core
