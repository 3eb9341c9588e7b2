// helio_floor and helio_ceil: floor and ceil through the compiler's builtins where it has
// them. PoCL's library floor is a score of compares, blends and conversions per value, while
// the builtin lowers to one rounding instruction on x86; rounding is exact, so both give the
// same bits. A compiler without the builtins keeps the library's.
#if defined(__has_builtin)
#if __has_builtin(__builtin_floorf)
#define helio_floor(x) __builtin_floorf(x)
#endif
#endif
#ifndef helio_floor
#define helio_floor(x) floor(x)
#endif
#if defined(__has_builtin)
#if __has_builtin(__builtin_ceilf)
#define helio_ceil(x) __builtin_ceilf(x)
#endif
#endif
#ifndef helio_ceil
#define helio_ceil(x) ceil(x)
#endif
