// quatkit/detail/fast_math_guard.hpp — stops the build under -ffast-math
// (or -ffinite-math-only, -Ofast) unless the user opts in.
//
// Why: those flags let the compiler assume that no value is NaN or infinite,
// so std::isfinite(x) may compile to `true` and every errc::non_finite check
// of the try_* forms disappears, silently; -fassociative-math also reorders
// the rescaled norms and the series near 0 and π.  The error policy
// (result.hpp) cannot hold then.  Define QUATKIT_ALLOW_FAST_MATH before the
// first quatkit include (or with -DQUATKIT_ALLOW_FAST_MATH) to build anyway;
// what still holds is stated in the README ("Fast math").
#pragma once

#if !defined(QUATKIT_ALLOW_FAST_MATH) && \
    (defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__))
#error "quatkit: -ffast-math / -ffinite-math-only makes NaN and infinity undetectable, which breaks quatkit's error policy (the try_* forms could not report errc::non_finite). Build without it, or define QUATKIT_ALLOW_FAST_MATH to accept that (see the README, \"Fast math\")."
#endif
