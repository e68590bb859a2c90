// Counts every heap allocation of the test binary that links
// allocation_counter.cpp, so a test can prove a path allocates nothing.
#pragma once

#include <cstddef>

namespace lucid::test {

std::size_t heap_allocations();

}  // namespace lucid::test
