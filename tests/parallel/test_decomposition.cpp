// The block decomposition (src/parallel/decomposition.hpp) and the one-rank communicator. The
// references are counted by hand: which blocks a rank holds, who its neighbours are, and which
// factorisation cuts the fewest cell faces.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

#include "parallel/comm.hpp"
#include "parallel/decomposition.hpp"

using namespace cloglb::parallel;

TEST(Decomposition, SplitsTheCellsAsEvenlyAsTheyGo) {
  const Decomposition d{{10, 7, 4}, {3, 2, 1}, {false, false, false}};
  // 10 cells over 3 blocks: 4, 3, 3; 7 over 2: 4, 3
  EXPECT_EQ(d.first_cell(0, 0), 0);
  EXPECT_EQ(d.first_cell(0, 1), 4);
  EXPECT_EQ(d.first_cell(0, 2), 7);
  EXPECT_EQ(d.first_cell(0, 3), 10);
  const Block b = d.block(5);  // index (2, 1, 0)
  EXPECT_EQ(b.offset, (std::array<int, 3>{7, 4, 0}));
  EXPECT_EQ(b.cells, (std::array<int, 3>{3, 3, 4}));
  EXPECT_EQ(b.neighbour, (std::array<int, 6>{4, -1, 2, -1, -1, -1}));
}

TEST(Decomposition, PeriodicAxesWrapToTheBlockOnTheOtherSide) {
  const Decomposition d{{8, 8, 8}, {2, 1, 1}, {true, true, false}};
  const Block b = d.block(1);
  EXPECT_EQ(b.neighbour, (std::array<int, 6>{0, 0, 1, 1, -1, -1}));
  EXPECT_EQ(d.block(0).neighbour, (std::array<int, 6>{1, 1, 0, 0, -1, -1}));
}

TEST(Decomposition, ChoosesTheFactorisationWithTheSmallestCut) {
  // a long channel: cutting across x is cheapest
  EXPECT_EQ(choose_blocks(4, {400, 40, 20}), (std::array<int, 3>{4, 1, 1}));
  // a cube: 2 x 2 x 1 cuts 2 n^2 faces, 4 x 1 x 1 cuts 3 n^2; ties go to more blocks along x
  EXPECT_EQ(choose_blocks(4, {32, 32, 32}), (std::array<int, 3>{2, 2, 1}));
  EXPECT_EQ(choose_blocks(8, {32, 32, 32}), (std::array<int, 3>{2, 2, 2}));
  EXPECT_EQ(choose_blocks(3, {2, 9, 2}), (std::array<int, 3>{1, 3, 1}));
  EXPECT_EQ(choose_blocks(1, {5, 5, 5}), (std::array<int, 3>{1, 1, 1}));
  EXPECT_THROW(choose_blocks(7, {2, 2, 2}), std::invalid_argument);
}

TEST(Decomposition, NamedBlocksMustFitTheRanksAndTheGrid) {
  EXPECT_NO_THROW(check_blocks({2, 1, 2}, 4, {8, 8, 8}));
  EXPECT_THROW(check_blocks({2, 2, 2}, 4, {8, 8, 8}), std::invalid_argument);
  EXPECT_THROW(check_blocks({1, 1, 9}, 9, {8, 8, 8}), std::invalid_argument);
  try {
    check_blocks({3, 1, 1}, 4, {8, 8, 8});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("product must equal the rank count"), std::string::npos);
  }
}

TEST(Comm, ReadsTheLauncherRankCount) {
  unsetenv("OMPI_COMM_WORLD_SIZE"), unsetenv("PMI_SIZE"), unsetenv("MV2_COMM_WORLD_SIZE");
  EXPECT_EQ(launched_ranks(), 1);
  setenv("PMI_SIZE", "3", 1);
  EXPECT_EQ(launched_ranks(), 3);
  unsetenv("PMI_SIZE");
}

TEST(Comm, OneRankExchangesWithItself) {
  const Comm c = Comm::self();
  EXPECT_EQ(c.size(), 1);
  const double out[2] = {1.5, -2.0};
  double in[2] = {0, 0};
  const Comm::Send s{0, 7, out, sizeof out};
  const Comm::Receive r{0, 7, in, sizeof in};
  c.exchange({&s, 1}, {&r, 1});
  EXPECT_EQ(in[0], 1.5);
  EXPECT_EQ(in[1], -2.0);
  EXPECT_EQ(c.sum(std::int64_t(41)), 41);
  const auto all = c.all_gather(std::vector<int>{3, 4});
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0], (std::vector<int>{3, 4}));
}
