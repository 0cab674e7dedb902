// Links the standalone translation units (one per generated header, compiled as strict C++14 in their
// own object library) and checks their instantiations run and give finite results.
#include <catch2/catch.hpp>

int standalone_default_solver_probe();
int standalone_solver_probe();
int standalone_linear_solve_probe();

TEST_CASE("Each generated header compiles alone as strict C++14 and its functions run finitely", "[generated]") {
  CHECK(standalone_default_solver_probe() == 0);
  CHECK(standalone_solver_probe() == 0);
  CHECK(standalone_linear_solve_probe() == 0);
}
