// The accuracy benchmark's JSON numbers the kicks of a recording from 1, as
// kicks.json, kicks.csv, the report and the terminal do.
#include <gtest/gtest.h>

#include "kicktrack/sim/simulate.hpp"
#include "scoring.hpp"
#include "summary.hpp"

namespace kt::bench {
namespace {

TEST(BenchKickNumbers, TheJsonCountsTheKicksOfARecordingFromOne) {
  const sim::Simulation sim = sim::simulate(21, sim::scenario_settings("session"));
  ASSERT_GE(sim.kicks.size(), 2u);
  const RecordingScore missed = score_recording(sim, Analysis{});  // every kick missed: still numbered
  ASSERT_EQ(missed.kicks.size(), sim.kicks.size());
  for (std::size_t i = 0; i < missed.kicks.size(); ++i) {
    const nlohmann::json j = to_json(missed.kicks[i]);
    EXPECT_EQ(j.at("kick").get<int>(), static_cast<int>(i) + 1);
    EXPECT_EQ(j.at("seed").get<std::uint64_t>(), 21u);
  }
}

}  // namespace
}  // namespace kt::bench
