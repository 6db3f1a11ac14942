// Counts calls of the global operator new, for the "no heap allocation in Step once warm" tests (STYLE.md
// point 6). A test program that includes this links tests/support/heap_counter.cpp, which replaces the global
// operator new and delete of that program.
#pragma once

namespace tumble::testing {

/// How many times operator new (single or array) has been called in this program so far.
long HeapAllocationCount();

} // namespace tumble::testing
