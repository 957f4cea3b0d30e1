#pragma once
// The priority of the cache's own background threads (the band prefill, the leaf pool).

#include <sys/resource.h>
#include <unistd.h>

namespace overcoat {

// A low priority, but not SCHED_IDLE or nice 19: the prefill holds the cache's locks for
// short spells, and a thread that busy cores never schedule would hold up the painting
// (measured: 4x slower strokes under SCHED_IDLE with both cores loaded). At nice 10 it gets
// about a tenth of a core that the painting also wants.
inline void lowerThisThreadsPriority() { setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10); }

}  // namespace overcoat
