// Test-only heap allocation counter (alloc_counter.cpp replaces the global
// operator new): checks that code does not allocate between start() and stop().
#pragma once

namespace testing_alloc {
void reset();
void start();
void stop();
long count();
}  // namespace testing_alloc
