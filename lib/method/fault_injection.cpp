#include "lib/method/fault_injection.hpp"

#ifdef SPHCONV_FAULT_INJECTION
#include <atomic>

namespace sphconv::fault_injection {

namespace {
// Global on purpose: the defect must reach code that no test can hand a flag
// to.  It exists only in sphconv_lib_faults.
std::atomic<Fault> active{Fault::none};
}  // namespace

void inject(Fault fault) { active.store(fault); }
bool injected(Fault fault) { return active.load(std::memory_order_relaxed) == fault; }

}  // namespace sphconv::fault_injection
#endif
