// The BLAS behind Ipopt's MUMPS and SuiteSparseQR, pinned to one thread. Private to the nlp layer.
#pragma once

namespace crutchgait::nlp {

/// A multithreaded BLAS changes the rounding of every factorization with the thread count (the same gait
/// problem took 47 Ipopt iterations on two threads and 57 on one), and on a loaded machine its spinning
/// threads cost more than they gain (a SuiteSparseQR rank of the 2D gait problem's active set took 37 s
/// with two OpenBLAS threads, 2.5 s with one). Looked up at run time because the BLAS is whichever the
/// system provides (OpenBLAS exposes the call, reference BLAS is single-threaded anyway).
void useSingleThreadedBlas();

}  // namespace crutchgait::nlp
