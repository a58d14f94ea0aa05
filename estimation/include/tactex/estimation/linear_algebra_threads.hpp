// Threads of the dense linear algebra. The Gaussian-process belief's Cholesky algebra (and
// Ipopt's MUMPS) call BLAS/LAPACK through the generic libblas.so.3 / liblapack.so.3, which
// Debian resolves at run time to OpenBLAS or to the reference BLAS. OpenBLAS starts one thread
// per core and splits every large call over all of them: N workers each fitting a belief would
// run N x cores threads, and results change in their last digits with the thread count.
//
// Policy: one BLAS thread per worker. Parallelism comes from the workers (a campaign's missions),
// each BLAS call runs on its caller's thread, and results do not depend on the machine's core
// count or on how many workers run. A program calls useLinearAlgebraThreadPolicy() once before
// starting its workers (the tactex program does, first thing in main); OPENBLAS_NUM_THREADS in
// the environment overrides the policy. The library itself changes nothing unless asked.
#pragma once

namespace tactex::estimation {

// BLAS threads per worker under the project's policy.
inline constexpr int kLinearAlgebraThreadsPerWorker = 1;

// Sets how many threads OpenBLAS uses per call, for the whole process, through
// openblas_set_num_threads found at run time (the library links the generic BLAS). Returns
// false and changes nothing when the process's BLAS is not OpenBLAS (the reference BLAS has no
// threads). Throws std::invalid_argument when `threads` < 1. Not to be called while another
// thread is inside a BLAS call.
bool setLinearAlgebraThreads(int threads);

// OpenBLAS's threads per call now; 0 when the process's BLAS is not OpenBLAS.
[[nodiscard]] int linearAlgebraThreads();

// Applies the policy: setLinearAlgebraThreads(kLinearAlgebraThreadsPerWorker), unless
// OPENBLAS_NUM_THREADS is set in the environment (then OpenBLAS's own reading of it stands).
// Returns linearAlgebraThreads() afterwards.
int useLinearAlgebraThreadPolicy();

}  // namespace tactex::estimation
