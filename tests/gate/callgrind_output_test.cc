// Reading the Ir total out of callgrind output files.
#include "bench/gate/callgrind_output.h"

#include <gtest/gtest.h>

#include <string>

namespace herdbench::gate {
namespace {

TEST(CallgrindOutput, ReadsTheTotalsLine) {
  const std::string text =
      "# callgrind format\nversion: 1\ncreator: callgrind-3.19.0\n"
      "positions: line\nevents: Ir\nsummary: 0\n\n"
      "fn=(1) f\n0 300\n\ntotals: 2815931\n";
  EXPECT_EQ(ParseCallgrindInstructionTotal(text, "t"), 2815931u);
}

TEST(CallgrindOutput, PicksTheIrColumnAmongSeveralEvents) {
  const std::string text =
      "events: Dr Ir Dw\nsummary: 1 2 3\ntotals: 10 20 30\n";
  EXPECT_EQ(ParseCallgrindInstructionTotal(text, "t"), 20u);
}

TEST(CallgrindOutput, SumsTotalsOverParts) {
  const std::string text =
      "part: 1\nevents: Ir\ntotals: 100\npart: 2\nevents: Ir\ntotals: 23\n";
  EXPECT_EQ(ParseCallgrindInstructionTotal(text, "t"), 123u);
}

TEST(CallgrindOutput, FallsBackToSummaryWithoutTotals) {
  EXPECT_EQ(ParseCallgrindInstructionTotal("events: Ir\nsummary: 77\n", "t"),
            77u);
}

TEST(CallgrindOutput, RejectsWhatIsNotAnInstructionTotal) {
  for (const std::string& text :
       {std::string("totals: 5\n"), std::string("events: Dr\ntotals: 5\n"),
        std::string("events: Ir\n"), std::string("events: Ir\ntotals: x\n"),
        std::string("events: Ir\ntotals: -5\n"), std::string("")}) {
    try {
      ParseCallgrindInstructionTotal(text, "cg.out");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const CallgrindOutputError& e) {
      EXPECT_NE(std::string(e.what()).find("cg.out"), std::string::npos)
          << e.what();
    }
  }
}

TEST(CallgrindOutput, NamesAnUnreadableFile) {
  try {
    ReadCallgrindInstructionTotal("/nonexistent/callgrind.out");
    FAIL() << "no error";
  } catch (const CallgrindOutputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/callgrind.out"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace herdbench::gate
