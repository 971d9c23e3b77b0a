#include "onboard/app/heap.hpp"

#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>

namespace pecman::onboard::app {
namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kGlibcMalloc = false;  // the sanitizer's allocator replaces glibc's
#else
constexpr bool kGlibcMalloc = true;
#endif

// A 1 MiB block freed and allocated again (Cyclone's receive buffers) is an
// mmap of its own both times: with glibc's dynamic threshold the first free
// raised the threshold and the second block came from the heap (hblks 0).
TEST(Heap, LargeBlocksStayMmappedAfterAFree) {
  if (!kGlibcMalloc) GTEST_SKIP() << "sanitizer allocator: mallopt/mallinfo2 do not apply";
  ASSERT_TRUE(fixMmapThreshold());
  constexpr std::size_t kBlock = std::size_t{1} << 20;
  void* a = std::malloc(kBlock);
  ASSERT_NE(a, nullptr);
  EXPECT_GE(mallinfo2().hblks, 1u);
  std::free(a);
  void* b = std::malloc(kBlock);
  ASSERT_NE(b, nullptr);
  EXPECT_GE(mallinfo2().hblks, 1u) << "the second 1 MiB block came from the heap";
  std::free(b);
}

}  // namespace
}  // namespace pecman::onboard::app
