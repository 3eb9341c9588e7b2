// helio_floor: floor through the compiler's builtin where it has one. PoCL's library floor
// is a score of compares, blends and conversions per value, while the builtin lowers to one
// rounding instruction on x86; floor is exact, so both give the same bits.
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
