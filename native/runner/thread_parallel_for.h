// Core's ParallelFor (belief/parallel_for.h) on threads: the pieces are taken
// in turn by `threads` threads (the caller's among them) until none is left.
// What the pieces compute does not depend on it (core cuts and combines them
// by the problem's size alone), so a traced run on all cores writes the same
// numbers as on one.
#pragma once

#include "belief/parallel_for.h"

namespace hublab::cli {

// Runs the pieces on `threads` threads (at least 1; 1 runs them in order). An
// exception thrown by a piece stops the pieces not yet started and is rethrown.
ParallelFor thread_parallel_for(int threads);

// The machine's cores (at least 1): the default for the commands that trace.
int machine_threads();

}  // namespace hublab::cli
