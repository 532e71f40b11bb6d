#pragma once

#include <cstdio>
#include <cstdlib>

// Checks for programmer errors (never for bad input: that is an InputError).
// VOXSCOPE_CHECK is always on; VOXSCOPE_DCHECK only in builds without NDEBUG.
#define VOXSCOPE_CHECK(condition)                                                              \
    do {                                                                                       \
        if (!(condition)) {                                                                    \
            std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #condition); \
            std::abort();                                                                      \
        }                                                                                      \
    } while (false)

#ifdef NDEBUG
#define VOXSCOPE_DCHECK(condition) \
    do {                           \
    } while (false)
#else
#define VOXSCOPE_DCHECK(condition) VOXSCOPE_CHECK(condition)
#endif
