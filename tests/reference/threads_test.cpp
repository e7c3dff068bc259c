// Fields are read from several threads (lib/ computes cell averages in
// parallel): the one field with a cache (Lax–Oleinik's shock list per time)
// gives the same cell integrals from two threads as from one.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>

#include "reference/catalogue.hpp"
#include "reference/quadrature.hpp"

namespace sphconv::reference {
namespace {

TEST(Threads, LaxOleinikCellIntegralsAgree) {
  Problem p;
  p.flux = {"burgers", {}};
  p.velocity = {1.0};
  p.initial = {"sine", {{"offset", 0.5}, {"period", 2.0}}};
  p.domain = {"interval", {{"lo", std::vector<double>{-1.0}}, {"hi", std::vector<double>{1.0}}}};
  p.periodic = true;
  const int n = 200;
  auto run = [&](const Field<1>& u, int start, std::vector<double>& out) {
    for (int i = start; i < n; i += 2)
      for (double t : {1.5 / std::numbers::pi, 2.0 / std::numbers::pi})
        out[2 * i + (t > 0.55)] = cell_integral<1>(u, {{-1 + 2.0 * i / n}, {-1 + 2.0 * (i + 1) / n}}, t);
  };
  auto serial_field = make_exact<1>({"lax-oleinik", {}}, p);
  std::vector<double> serial(2 * n), parallel(2 * n);
  run(*serial_field, 0, serial);
  run(*serial_field, 1, serial);
  auto shared = make_exact<1>({"lax-oleinik", {}}, p);  // fresh cache
  std::thread a([&] { run(*shared, 0, parallel); });
  std::thread b([&] { run(*shared, 1, parallel); });
  a.join();
  b.join();
  for (int i = 0; i < 2 * n; ++i) EXPECT_EQ(serial[i], parallel[i]) << i;
}

}  // namespace
}  // namespace sphconv::reference
