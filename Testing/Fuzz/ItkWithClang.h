// Forced into the ITK-using sources of the fuzz build (clang). Debian's ITK
// 5.2 generated its compiler detection for GCC only and stops with
// "Unsupported compiler" under clang; clang 14 has every feature that GCC 10
// has, so the detection is read as GCC 10's and the macros are put back.
#pragma once
#if defined(__clang__)
#pragma push_macro("__clang__")
#pragma push_macro("__GNUC__")
#pragma push_macro("__GNUC_MINOR__")
#undef __clang__
#undef __GNUC__
#undef __GNUC_MINOR__
#define __GNUC__ 10
#define __GNUC_MINOR__ 2
#include <itk_compiler_detection.h>
#pragma pop_macro("__GNUC_MINOR__")
#pragma pop_macro("__GNUC__")
#pragma pop_macro("__clang__")
#endif
