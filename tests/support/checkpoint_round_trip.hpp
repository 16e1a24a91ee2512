#pragma once
// A checkpoint round trip through the Simulation API: simulation `a` of `scenario` runs `steps`
// steps, saves its state and runs `steps` more; simulation `b` of the same scenario restores the
// state and runs the same `steps`: every history column must then be equal, bit for bit. Returns
// the saved bytes (for checks of the records) and `a`'s last row.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "run/simulation.hpp"
#include "solver/state_archive.hpp"

namespace wheelsoil::testing {

inline std::pair<std::string, HistoryRecord> expect_checkpoint_continues(const Scenario& scenario, int steps) {
  Simulation a(scenario);
  for (int k = 0; k < steps; ++k) a.step();
  ArchiveWriter writer;
  Archive save(writer);
  a.visit(save);
  for (int k = 0; k < steps; ++k) a.step();
  Simulation b(scenario);
  ArchiveReader reader(writer.bytes());
  Archive load(reader);
  b.visit(load);
  for (int k = 0; k < steps; ++k) b.step();
  const HistoryRecord &ra = a.history_record(), &rb = b.history_record();
  EXPECT_EQ(ra.columns().size(), rb.columns().size());
  for (std::size_t c = 0; c < ra.columns().size() && c < rb.columns().size(); ++c)
    EXPECT_EQ(ra.columns()[c].value, rb.columns()[c].value) << ra.columns()[c].full_name();
  return {writer.bytes(), ra};
}

}  // namespace wheelsoil::testing
