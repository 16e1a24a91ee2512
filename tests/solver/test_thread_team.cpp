// The team that runs the soil step's passes (solver/thread_team.hpp): every member runs a task
// once, the caller as member 0; a barrier makes what each member wrote before it visible to all
// after it; an exception reaches the caller without leaving a member waiting; the slices of a
// count cover it once. These are exact facts (counts, sums of integers): no tolerance.
#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

#include "solver/thread_team.hpp"

namespace wheelsoil {
namespace {

TEST(ThreadTeam, EveryMemberRunsTheTaskOnceAndTheCallerIsMemberZero) {
  for (std::size_t members : {1, 2, 3, 5}) {
    ThreadTeam team(members);
    ASSERT_EQ(team.size(), members);
    std::vector<int> runs(members, 0);
    std::vector<std::thread::id> ids(members);
    auto task = [&](std::size_t m) {
      ++runs[m];
      ids[m] = std::this_thread::get_id();
    };
    for (int r = 0; r < 100; ++r) team.run(task);
    EXPECT_EQ(runs, std::vector<int>(members, 100)) << members << " members";
    EXPECT_EQ(ids[0], std::this_thread::get_id());
    for (std::size_t m = 1; m < members; ++m) EXPECT_NE(ids[m], ids[0]) << "member " << m;
  }
}

// Each member writes its slot, passes a barrier, and reads every slot: a barrier that let a
// member through early, or made a write visible late, gives a wrong sum in some of the rounds.
TEST(ThreadTeam, WritesBeforeABarrierAreSeenByEveryMemberAfterIt) {
  const std::size_t members = 3;
  ThreadTeam team(members);
  std::vector<long> slot(members, 0), seen(members, 0);
  long wrong = 0;
  for (long round = 1; round <= 2000; ++round) {
    auto task = [&](std::size_t m) {
      slot[m] = round * long(m + 1);
      team.barrier();
      seen[m] = std::accumulate(slot.begin(), slot.end(), 0L);
      team.barrier();
      slot[m] = 0;  // after every member has read: the next round starts from zeros
    };
    team.run(task);
    for (long s : seen) wrong += s != round * 6 ? 1 : 0;
  }
  EXPECT_EQ(wrong, 0);
}

TEST(ThreadTeam, AnExceptionOfAMemberReachesTheCallerAndTheTeamRunsAgain) {
  ThreadTeam team(3);
  auto thrower = [&](std::size_t m) {
    if (m == 2) throw std::runtime_error("member 2");
  };
  EXPECT_THROW(team.run(thrower), std::runtime_error);
  std::atomic<int> counted{0};
  auto task = [&](std::size_t) { counted.fetch_add(1); };
  team.run(task);
  EXPECT_EQ(counted.load(), 3);
}

// Member 1 throws before the barrier that the others wait at: without the release they would
// wait for ever (ctest's timeout would end the test).
TEST(ThreadTeam, AnExceptionBeforeABarrierReleasesTheMembersThatWaitThere) {
  ThreadTeam team(3);
  std::atomic<int> after_barriers{0};
  auto task = [&](std::size_t m) {
    if (m == 1) throw std::invalid_argument("before the barrier");
    team.barrier();
    team.barrier();
    after_barriers.fetch_add(1);
  };
  EXPECT_THROW(team.run(task), std::invalid_argument);
  EXPECT_EQ(after_barriers.load(), 2);
  std::vector<long> slot(3, 0), seen(3, 0);
  auto sums = [&](std::size_t m) {  // the barriers of the next run wait again
    slot[m] = long(m + 1);
    team.barrier();
    seen[m] = slot[0] + slot[1] + slot[2];
  };
  team.run(sums);
  EXPECT_EQ(seen, std::vector<long>(3, 6));
}

TEST(ThreadTeam, ResizingStartsAndStopsMembers) {
  ThreadTeam team;
  EXPECT_EQ(team.size(), 1u);
  for (std::size_t members : {4, 2, 1, 3}) {
    team.resize(members);
    std::atomic<std::size_t> count{0};
    auto task = [&](std::size_t) { count.fetch_add(1); };
    team.run(task);
    EXPECT_EQ(count.load(), members);
  }
}

TEST(ThreadTeam, SlicesCoverACountOnceInMemberOrder) {
  for (std::size_t members = 1; members <= 5; ++members)
    for (std::size_t count : {0, 1, 4, 7, 81}) {
      std::size_t next = 0;
      for (std::size_t m = 0; m < members; ++m) {
        const TeamSlice s = team_slice(count, m, members);
        EXPECT_EQ(s.begin, next) << count << " items, member " << m << " of " << members;
        EXPECT_LE(s.begin, s.end);
        next = s.end;
      }
      EXPECT_EQ(next, count);
    }
}

}  // namespace
}  // namespace wheelsoil
