// The main of the tests run under mpirun: MPI for the life of the tests, and the report printed by
// rank 0 only (every test's verdict is reduced over the ranks, so rank 0 sees every failure).
#include <gtest/gtest.h>

#include "parallel/comm.hpp"

int main(int argc, char** argv) {
  cloglb::parallel::Session session(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (!cloglb::parallel::Comm::world().is_root()) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
