// The regression check bites: with each small defect of lib/method/fault_injection.hpp
// compiled in and switched on, the check of a study the defect touches fails;
// with none switched on, the same build passes (so the failures come from the
// defect, not from the build).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "lib/method/fault_injection.hpp"
#include "tests/regression/regression_check.hpp"

namespace {

using namespace sphconv::regression;
using sphconv::fault_injection::Fault;

const std::string source_dir = SPHCONV_SOURCE_DIR;

struct Case {
  Fault fault;
  std::string study;  // a study of the regression set that the defect touches
  std::string label;
};

Comparison check_with(Fault fault, const std::string& study) {
  const auto set = load_set(source_dir + "/tests/regression/set.toml");
  const auto it = std::find_if(set.begin(), set.end(), [&](const Entry& e) { return e.name == study; });
  if (it == set.end()) throw std::runtime_error(study + " is not in the regression set");
  sphconv::fault_injection::inject(fault);
  const Measurement observed = measure(source_dir, *it);
  sphconv::fault_injection::inject(Fault::none);
  return compare(read_baseline(source_dir + "/tests/baselines/" + study + ".toml"), observed,
                 load_tolerance(source_dir + "/tests/baselines/tolerances.toml", study));
}

class FaultInjection : public ::testing::TestWithParam<Case> {};

TEST_P(FaultInjection, TheRegressionCheckFails) {
  const Case& c = GetParam();
  const Comparison with_fault = check_with(c.fault, c.study);
  EXPECT_GT(with_fault.failures, 0) << c.label << " went unnoticed on " << c.study << ":\n" << with_fault.report();
  // What the reader of a failure sees (the first lines).
  std::cout << c.label << " on " << c.study << ": " << with_fault.failures << " of " << with_fault.values
            << " values fail; largest relative deviation of an error " << with_fault.max_error_deviation << "\n";
  const Comparison without = check_with(Fault::none, c.study);
  EXPECT_EQ(without.failures, 0) << "the fault-injection build fails " << c.study << " without a fault:\n"
                                 << without.report();
}

INSTANTIATE_TEST_SUITE_P(
    Defects, FaultInjection,
    ::testing::Values(Case{Fault::centred_flux, "burgers-sine-smooth-theory", "Godunov replaced by the centred flux"},
                      Case{Fault::cutoff_width_10_percent, "boundary-shock-forces", "chi^kappa with kappa' 10% too large"},
                      Case{Fault::ghost_disc_weight_one, "disc-rotation-ghost", "disc ghost weight (2R - r)/r replaced by 1"},
                      Case{Fault::last_step_not_cut, "boundary-shock-ghost", "last time step not cut to t_end"}),
    [](const ::testing::TestParamInfo<Case>& info) {
      switch (info.param.fault) {
        case Fault::centred_flux: return std::string("CentredFlux");
        case Fault::cutoff_width_10_percent: return std::string("CutoffWidth10Percent");
        case Fault::ghost_disc_weight_one: return std::string("GhostDiscWeightOne");
        case Fault::last_step_not_cut: return std::string("LastStepNotCut");
        default: return std::string("None");
      }
    });

}  // namespace
