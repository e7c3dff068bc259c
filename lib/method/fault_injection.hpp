// Test-only defects, so that a test can show the regression check of
// tests/regression/ fails when the scheme is slightly wrong.  They exist only
// in the library target sphconv_lib_faults (compiled with
// SPHCONV_FAULT_INJECTION); in sphconv_lib, which the sphconv executable and
// every other test link, `injected` is a constant false and each hook
// compiles away.
#pragma once

namespace sphconv::fault_injection {

enum class Fault {
  none,
  centred_flux,            // Godunov replaced by the centred flux ½(φ(u) + φ(v))
  cutoff_width_10_percent, // χ^κ of (25) evaluated with κ' 10% too large
  ghost_disc_weight_one,   // the disc ghost weight (2R − r)/r replaced by 1
  last_step_not_cut,       // the last time step not cut to land on t_end
};

#ifdef SPHCONV_FAULT_INJECTION
// The defect in force (none by default); set by the fault-injection test only.
void inject(Fault fault);
bool injected(Fault fault);
#else
constexpr bool injected(Fault) { return false; }
#endif

}  // namespace sphconv::fault_injection
