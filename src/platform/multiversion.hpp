#pragma once
// Function multiversioning of the hot block kernels (docs/performance.md).
//
// WHEELSOIL_MULTIVERSION before a function's definition compiles it three times: for the
// portable target of the build (x86-64-v2: SSE4.2, two doubles per vector), for AVX2 (four
// doubles per vector) and for x86-64-v4 (AVX-512: eight doubles per vector); the loader picks the
// widest clone that the processor has (GCC's target_clones, resolved once through an ifunc). No
// clone may contract a * b + c into a fused multiply-add (x86-64-v4 has FMA, but the build passes
// -ffp-contract=off, and AVX2 alone does not enable it), and the kernels hold no reductions whose
// order depends on the vector width (the energies are summed in four fixed lanes, LaneSum): every
// clone rounds every operation of every element the same way, so a run gives the same bits on any
// of the three kinds of processor.
//
// Other compilers and targets get the portable function alone.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(WHEELSOIL_NO_MULTIVERSION)
#define WHEELSOIL_MULTIVERSION __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define WHEELSOIL_MULTIVERSION
#endif

// Before a loop whose iterations touch disjoint data (the elements of a chunk, the nodes of a
// run): tells the compiler so, since it cannot prove that the whole-mesh arrays do not overlap,
// and the loop is vectorised without run-time overlap checks.
// Clang builds only the fuzz targets here, with sanitizers, where its vectoriser declines these
// loops and would warn that the request failed: nothing for clang.
#if defined(__clang__)
#define WHEELSOIL_INDEPENDENT_ITERATIONS
#elif defined(__GNUC__)
#define WHEELSOIL_INDEPENDENT_ITERATIONS _Pragma("GCC ivdep")
#else
#define WHEELSOIL_INDEPENDENT_ITERATIONS
#endif
