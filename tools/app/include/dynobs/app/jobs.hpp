// Runs independent jobs on a few worker threads (each job is deterministic on its own, so the
// results do not depend on the number of workers or on the order they finish in).
#pragma once

#include <functional>

namespace dynobs::app {

/// Calls job(i) for i in [0, n) on `workers` threads (<= 0: the machine's cores). The first
/// exception stops handing out jobs and is rethrown after the running ones finish.
void run_parallel(int n, int workers, const std::function<void(int)>& job);

}  // namespace dynobs::app
