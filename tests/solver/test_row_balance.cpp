// The shares of the rows among a team's members (solver/row_balance.hpp). Each "step" below
// times a member's band as its rows over its true speed, as a processor of that speed would;
// the bands must then come to the rows in proportion to the speeds, to the nearest row (the
// bands are whole rows: a tolerance of one row), keep one row for every member, and always
// cover the rows once.
#include <gtest/gtest.h>

#include <vector>

#include "solver/row_balance.hpp"

namespace wheelsoil {
namespace {

std::size_t rows_of(const RowBalance& b, std::size_t m) {
  return b.band(m).end - b.band(m).begin;
}

void step(RowBalance& b, const std::vector<double>& speed) {
  for (std::size_t m = 0; m < b.members(); ++m) b.record(m, double(rows_of(b, m)) / speed[m]);
  b.rebalance();
}

void expect_cover(const RowBalance& b) {
  std::size_t next = 0;
  for (std::size_t m = 0; m < b.members(); ++m) {
    EXPECT_EQ(b.band(m).begin, next) << "member " << m;
    next = b.band(m).end;
  }
  EXPECT_EQ(next, b.rows());
}

TEST(RowBalance, StartsWithEqualBandsAndKeepsThemForEqualSpeeds) {
  RowBalance b;
  b.reset(80, 2);
  EXPECT_EQ(rows_of(b, 0), 40u);
  for (int s = 0; s < 50; ++s) step(b, {1.0e6, 1.0e6});
  EXPECT_EQ(rows_of(b, 0), 40u);
  EXPECT_EQ(rows_of(b, 1), 40u);
  expect_cover(b);
}

TEST(RowBalance, AFasterMemberComesToTakeRowsInProportionToItsSpeed) {
  RowBalance b;
  b.reset(81, 3);
  const std::vector<double> speed = {3.0e6, 1.0e6, 2.0e6};  // shares 1/2, 1/6, 1/3 of 81 rows
  for (int s = 0; s < 200; ++s) step(b, speed);
  EXPECT_NEAR(double(rows_of(b, 0)), 40.5, 1.0);
  EXPECT_NEAR(double(rows_of(b, 1)), 13.5, 1.0);
  EXPECT_NEAR(double(rows_of(b, 2)), 27.0, 1.0);
  expect_cover(b);
}

// A member that becomes slow gives rows away within a few tens of steps (the average speed
// weighs the latest step by kLatestWeight: after 40 steps the old speed weighs 0.8^40 < 1e-3).
TEST(RowBalance, BandsFollowAChangeOfSpeed) {
  RowBalance b;
  b.reset(100, 2);
  for (int s = 0; s < 100; ++s) step(b, {1.0e6, 1.0e6});
  for (int s = 0; s < 60; ++s) step(b, {1.0e6, 0.25e6});
  EXPECT_NEAR(double(rows_of(b, 0)), 80.0, 1.0);
  expect_cover(b);
}

TEST(RowBalance, EveryMemberKeepsARowHoweverSlow) {
  RowBalance b;
  b.reset(10, 4);
  for (int s = 0; s < 100; ++s) step(b, {1.0e9, 1.0, 1.0, 1.0e9});
  for (std::size_t m = 0; m < 4; ++m) EXPECT_GE(rows_of(b, m), 1u) << "member " << m;
  expect_cover(b);
}

TEST(RowBalance, FewerRowsThanMembersKeepsEqualBands) {
  RowBalance b;
  b.reset(2, 3);
  step(b, {1.0, 2.0, 3.0});
  expect_cover(b);
  EXPECT_EQ(rows_of(b, 0) + rows_of(b, 1) + rows_of(b, 2), 2u);
}

}  // namespace
}  // namespace wheelsoil
