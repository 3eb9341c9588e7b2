#pragma once
// Whether this build runs under a sanitizer that changes how much memory stays resident:
// AddressSanitizer keeps freed blocks in quarantine and pads every allocation, ThreadSanitizer
// maps shadow memory for what is touched. Resident-memory bounds measure the release
// allocator; under these the tests that assert them say so and check everything else.
namespace helio::testing {

#if defined(__has_feature)
#define HELIO_HAS_FEATURE(x) __has_feature(x)
#else
#define HELIO_HAS_FEATURE(x) 0
#endif

// The sanitizer's name, or nullptr in an ordinary build.
constexpr const char* memory_instrumentation() {
#if defined(__SANITIZE_ADDRESS__) || HELIO_HAS_FEATURE(address_sanitizer)
  return "AddressSanitizer";
#elif defined(__SANITIZE_THREAD__) || HELIO_HAS_FEATURE(thread_sanitizer)
  return "ThreadSanitizer";
#else
  return nullptr;
#endif
}

#undef HELIO_HAS_FEATURE

}  // namespace helio::testing
