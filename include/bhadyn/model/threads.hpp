#pragma once
// Independent work on every core of one machine (issue 17): sweep variants, forced-map rows,
// lateral-map points. OpenMP (gcc's libgomp) runs the tasks; each task writes only its own slot
// of the caller's output, so the results are the same bit for bit whatever the thread count.
//
// Thread safety of what the tasks call (checked for issue 17): every CHOLMOD factorisation owns
// its cholmod_common (fem::SparseFactor -> Eigen::CholmodDecomposition, one per object), Spectra
// keeps its state in the solver object, the reference BLAS / LAPACK of Debian (zgbtrf / zgbtrs
// of the forced solver) keep no state between calls, and the function-local statics of the code
// (unit tables, the analysis registry, the tool library) are const after their thread-safe
// initialisation.

#include <functional>

namespace bhadyn::model {

// The number of threads for a request: `requested` when > 0, else every core of the machine.
int thread_count(int requested);

// Runs task(i) for i = 0 .. count - 1 on `threads` threads (<= 0: every core), in any order.
// An exception in a task stops the tasks not yet started; after all running tasks return, the
// exception of the lowest index is rethrown (the same one a single thread would throw first).
void parallel_for(int count, int threads, const std::function<void(int)>& task);

}  // namespace bhadyn::model
