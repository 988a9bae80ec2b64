// The SCHED_FIFO priority tests run a jointd loop at: the default test run shares 2 cores
// between two tests, and a SCHED_OTHER loop was seen waking 66 ms late there (a true overrun
// fault, max_cycle_gap 50 ms, in a test that moves and expects no fault). Low, so it never
// competes with a rig started at the drives' priority; where SCHED_FIFO is refused jointd
// says so and runs normal scheduling, as before.
#pragma once

namespace jointd::test {

inline constexpr const char* kLoopPriority = "10";

}  // namespace jointd::test
