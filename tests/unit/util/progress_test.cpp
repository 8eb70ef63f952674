// Tests of lq/util/progress.h: report() hands the fraction and phase to the callback as given,
// tolerates a null callback, and turns a "stop" answer into lq::Cancelled.
#include "lq/util/progress.h"

#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "lq/util/errors.h"

namespace lq {
namespace {

TEST(Progress, ReportPassesFractionAndPhaseThrough) {
  std::vector<std::pair<double, std::string>> calls;
  const Progress record = [&](double fraction, const std::string& phase) {
    calls.emplace_back(fraction, phase);
    return true;
  };
  report(record, 0.0, "setup");
  report(record, 0.25, "solve");
  report(record, 1.0, "solve");
  const std::vector<std::pair<double, std::string>> expected{{0.0, "setup"}, {0.25, "solve"}, {1.0, "solve"}};
  EXPECT_EQ(calls, expected);
}

TEST(Progress, ANullCallbackIsAllowed) {
  EXPECT_NO_THROW(report(Progress{}, 0.5, "anything"));
  EXPECT_NO_THROW(report(nullptr, 1.0, "anything"));
}

TEST(Progress, NoProgressNeverCancels) {
  const Progress p = no_progress();
  ASSERT_TRUE(p);
  for (double f : {0.0, 0.5, 1.0}) EXPECT_TRUE(p(f, "phase"));
  EXPECT_NO_THROW(report(p, 1.0, "phase"));
}

// Returning false asks to stop: report() throws Cancelled at that call, and only at that call.
TEST(Progress, AStopAnswerThrowsCancelledAtThatCall) {
  int calls = 0;
  const Progress stop_at_third = [&](double, const std::string&) { return ++calls < 3; };
  EXPECT_NO_THROW(report(stop_at_third, 0.1, "p"));
  EXPECT_NO_THROW(report(stop_at_third, 0.2, "p"));
  EXPECT_THROW(report(stop_at_third, 0.3, "p"), Cancelled);
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace lq
