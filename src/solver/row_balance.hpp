#pragma once
// How the rows of the grid are shared among the members of a ThreadTeam (docs/performance.md,
// "Threads").
//
// The processors of a shared machine do not run at one speed: on a virtual machine each is a
// thread of the host, which runs other work beside it, and one processor was measured at half
// the speed of the other for seconds at a time. Equal bands of rows then leave the fast member
// waiting for the slow one at every barrier, and two threads ran slower than one.
//
// A RowBalance gives each member a band of consecutive rows in proportion to its measured speed:
// each member records the time it took for its band, and rebalance() updates each member's
// speed (rows per second, an exponential average over the steps, so that one slow step does not
// move the bands) and sets the bands from them. Every member keeps at least one row. Which
// member takes which row does not change the results: the passes compute every row the same way
// in any band, and reduce per row in row order.
#include <cstddef>
#include <vector>

#include "solver/thread_team.hpp"

namespace wheelsoil {

class RowBalance {
 public:
  // The weight of the latest step in a member's average speed.
  static constexpr double kLatestWeight = 0.2;

  // Equal bands of `rows` rows for `members` members (at least 1; with fewer rows than members
  // some bands are empty), speeds unknown.
  void reset(std::size_t rows, std::size_t members);
  std::size_t rows() const { return rows_; }
  std::size_t members() const { return seconds_.size(); }
  TeamSlice band(std::size_t member) const { return {start_[member], start_[member + 1]}; }

  // Called by each member for its own band (no two members write the same slot).
  void record(std::size_t member, double seconds) { seconds_[member] = seconds; }
  // After every member has recorded: the members' speeds from their times, then the bands.
  void rebalance();

 private:
  std::size_t rows_ = 0;
  std::vector<std::size_t> start_{0, 0};  // member m's band is [start_[m], start_[m + 1])
  std::vector<double> seconds_;           // of the last pass, per member
  std::vector<double> speed_;             // rows per second, averaged; 0 while unknown
};

}  // namespace wheelsoil
