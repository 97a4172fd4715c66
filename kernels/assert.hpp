#pragma once
// ICETANK_ASSERT(cond, msg): a precondition or invariant inside the library (a bug if it fails, never a
// user's mistake: bad input is a typed exception with the file, element and fix, kernels/types/input_error.hpp).
//
// On in Debug builds (NDEBUG undefined) and in validation builds (CMake option ICETANK_VALIDATE=ON, which
// tools/sanitize.sh turns on for CI); in Release the condition is not even evaluated, so an assertion costs
// nothing where it is off, and may be as thorough as it likes where it is on (Box2D's B2_ASSERT and
// b2ValidateSolverSets follow the same split). The same builds also run the World validation pass after
// every stage of the step (kernels/world/world_validation.hpp).
//
// A failed assertion prints the condition, the message and the place, then aborts: a broken invariant leaves
// the state meaningless, and an exception thrown out of a parallel body could be caught and ignored. A device
// backend would call Kokkos::abort here instead (docs/architecture.md, "Kernels and a device backend").
#include <cstdio>
#include <cstdlib>

#if !defined(NDEBUG) || defined(ICETANK_VALIDATE)
#define ICETANK_VALIDATION_BUILD 1
#else
#define ICETANK_VALIDATION_BUILD 0
#endif

namespace icetank {

// True where ICETANK_ASSERT is on and the World is validated after each stage (see above).
inline constexpr bool kValidationBuild = ICETANK_VALIDATION_BUILD != 0;

namespace detail {
[[noreturn]] inline void assertionFailed(const char* condition, const char* message, const char* file, int line) {
  std::fprintf(stderr, "icetank: assertion failed at %s:%d: %s (%s)\n", file, line, message, condition);
  std::fflush(stderr);
  std::abort();
}
}  // namespace detail

}  // namespace icetank

#if ICETANK_VALIDATION_BUILD
#define ICETANK_ASSERT(cond, msg) \
  ((cond) ? static_cast<void>(0) : ::icetank::detail::assertionFailed(#cond, msg, __FILE__, __LINE__))
#else
// sizeof keeps the expression compiled (names checked, variables used) but never evaluated.
#define ICETANK_ASSERT(cond, msg) static_cast<void>(sizeof(static_cast<bool>(cond)))
#endif
