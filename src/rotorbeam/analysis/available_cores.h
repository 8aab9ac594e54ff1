#pragma once
// The cores this process may run on: those of its CPU affinity mask (taskset, a container's
// cpuset), which std::thread::hardware_concurrency ignores; at least 1.

namespace rotorbeam {

int AvailableCores();

}  // namespace rotorbeam
