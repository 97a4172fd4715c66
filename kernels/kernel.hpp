#pragma once
// ICETANK_KERNEL marks a function that a kernel body calls (ICETANK_KERNEL inline double f(...)): empty on
// the host, where TBB or a host Kokkos runs the bodies; a device backend makes it KOKKOS_FUNCTION
// (__host__ __device__), so that the same function compiles for both (docs/architecture.md lists which
// kernels would build unchanged). Its own header, without TBB, so that the data-layer headers
// (kernels/buffer.hpp, kernels/world/) can mark their helpers; kernels/parallel.hpp includes it.
#include <Kokkos_Macros.hpp>

#if defined(KOKKOS_ENABLE_CUDA) || defined(KOKKOS_ENABLE_HIP) || defined(KOKKOS_ENABLE_SYCL)
#define ICETANK_KERNEL KOKKOS_FUNCTION
#else
#define ICETANK_KERNEL
#endif

// ICETANK_FORCE_INLINE: a helper of a per-floe kernel that must be inlined into the kernel body. GCC keeps
// some large ones out of line, and then passes their results through memory; inlined, the compiler keeps
// them in registers and drops the outputs the caller does not read (perf/RESULTS.md 12.6: the fluid load's
// set-up and assembly, 6 ms of 73 at 10^6 floes). Inlining does not change the arithmetic (the build keeps
// -ffp-contract=off; tests compare state hashes bit for bit).
#if defined(__GNUC__) || defined(__clang__)
#define ICETANK_FORCE_INLINE inline __attribute__((always_inline))
#else
#define ICETANK_FORCE_INLINE inline
#endif
