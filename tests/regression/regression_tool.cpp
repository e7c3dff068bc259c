// regression_tool: writes the regression baselines (scripts/make-baselines
// calls it), checks a fresh run against them, and compares two baseline
// directories (how the tolerances' spread across builds was measured).
//
//   regression_tool write DIR --commit C [--jobs N]   measure the set, write DIR/NAME.toml
//   regression_tool check [DIR] [--jobs N]            measure the set, compare with DIR (default tests/baselines)
//   regression_tool spread DIR_A DIR_B                the largest relative deviation per study
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "lib/harness/build_identity.hpp"
#include "tests/regression/regression_check.hpp"

namespace {

using namespace sphconv::regression;

const std::string source_dir = SPHCONV_SOURCE_DIR;
const std::string set_file = source_dir + "/tests/regression/set.toml";
const std::string tolerances_file = source_dir + "/tests/baselines/tolerances.toml";

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::ostringstream s;
  s << std::put_time(std::gmtime(&now), "%Y-%m-%dT%H:%M:%SZ");
  return s.str();
}

int usage() {
  std::cerr << "usage: regression_tool write DIR --commit C [--jobs N] | check [DIR] [--jobs N] | spread DIR_A DIR_B\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage();
  std::string commit;
  int jobs = 1;
  std::vector<std::string> positional;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--commit" && i + 1 < args.size()) commit = args[++i];
    else if (args[i] == "--jobs" && i + 1 < args.size()) jobs = std::stoi(args[++i]);
    else positional.push_back(args[i]);
  }
  try {
    const std::vector<Entry> set = load_set(set_file);
    if (args[0] == "write" && positional.size() == 1 && !commit.empty()) {
      std::filesystem::create_directories(positional[0]);
      Provenance p{commit, sphconv::build_info(), utc_now(), "scripts/make-baselines"};
      for (const Entry& e : set) {
        const auto t0 = std::chrono::steady_clock::now();
        const Measurement m = measure(source_dir, e, jobs);
        write_baseline(positional[0] + "/" + e.name + ".toml", m, p);
        // Exact round trip, or the baseline could not be trusted.
        const Comparison c = compare(m, read_baseline(positional[0] + "/" + e.name + ".toml"), Tolerance{0.0});
        if (c.failures) {
          std::cerr << e.name << ": the written baseline does not read back exactly\n" << c.report();
          return 1;
        }
        std::cout << e.name << ": " << m.points.size() << " points, "
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
      }
      return 0;
    }
    if (args[0] == "check" && positional.size() <= 1) {
      const std::string dir = positional.empty() ? source_dir + "/tests/baselines" : positional[0];
      int failed = 0;
      for (const Entry& e : set) {
        const Comparison c =
            compare(read_baseline(dir + "/" + e.name + ".toml"), measure(source_dir, e, jobs),
                    load_tolerance(tolerances_file, e.name));
        std::cout << e.name << ": " << (c.failures ? "FAIL" : "ok") << ", largest relative deviation of an error "
                  << c.max_error_deviation << "\n";
        if (c.failures) std::cout << c.report(), ++failed;
      }
      return failed ? 1 : 0;
    }
    if (args[0] == "spread" && positional.size() == 2) {
      double overall = 0.0;
      for (const Entry& e : set) {
        const Comparison c = compare(read_baseline(positional[0] + "/" + e.name + ".toml"),
                                     read_baseline(positional[1] + "/" + e.name + ".toml"), Tolerance{1.0});
        std::cout << std::left << std::setw(30) << e.name << " largest relative deviation of an error "
                  << c.max_error_deviation << (c.failures ? "  (differs beyond errors: " + std::to_string(c.failures) + " values)" : "")
                  << "\n";
        if (c.failures) std::cout << c.report();
        overall = std::max(overall, c.max_error_deviation);
      }
      std::cout << "overall " << overall << "\n";
      return 0;
    }
  } catch (const std::exception& e) {
    std::cerr << "regression_tool: " << e.what() << "\n";
    return 1;
  }
  return usage();
}
