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
