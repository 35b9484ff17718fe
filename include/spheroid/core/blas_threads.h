#ifndef spheroid_core_blas_threads_h
#define spheroid_core_blas_threads_h

namespace Spheroid
{
  /**
   * One BLAS thread a rank, for every run of a Simulator (the program's,
   * a fit's forward runs, the tests').  The direct solvers' dense fronts
   * are small, so OpenBLAS's further threads gain almost nothing and spin
   * on the other cores, which a second rank or a fit's concurrent forward
   * runs need (doc/benchmarks.md, Fits); they also change the order of the
   * solvers' sums, so a run would not repeat its digits with another
   * thread count.  A user's own OPENBLAS_NUM_THREADS is kept.  OpenBLAS
   * reads that variable when it is loaded, so the count is set through its
   * own function, where OpenBLAS is the BLAS.
   */
  void
  use_one_blas_thread();
} // namespace Spheroid

#endif
