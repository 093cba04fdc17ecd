#pragma once
/// \file Compiler hints.

/// Inline every call inside the function it marks (GCC/Clang `flatten`). On the right-hand side's entry point it
/// makes the whole force model one function, as the design intends: without it GCC emits `specific_force` out of
/// line (measured: 62 against 78 ns per evaluation).
#if defined(__GNUC__)
#define LVTRAJ_FLATTEN [[gnu::flatten]]
#else
#define LVTRAJ_FLATTEN
#endif
