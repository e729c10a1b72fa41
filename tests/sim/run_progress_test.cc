// The progress line of long runs (sim/closed_loop/run_progress.h), on a fake clock so
// nothing depends on timing.
#include <herdbench/sim/closed_loop/run_progress.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace herdbench {
namespace {

class CountSamples : public ClosedLoopObserver {
 public:
  void OnSample(const ClosedLoopSample&) override { ++count; }
  int count = 0;
};

std::string Written(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text += static_cast<char>(c);
  return text;
}

TEST(RunProgress, WritesPercentAndEtaOnceTheRunIsLong) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  double now = 0.0;
  CountSamples next;
  // The fake clock moves 1 s per sample; check the clock every sample.
  RunProgress progress(
      next, 10, f, [&] { return now; }, 3.0, 1.0, 1);
  ClosedLoopSample sample;
  for (int k = 0; k < 10; ++k) {
    now += 1.0;
    progress.OnSample(sample);
  }
  progress.Finish();
  EXPECT_EQ(next.count, 10);  // every sample is passed on
  const std::string text = Written(f);
  std::fclose(f);
  EXPECT_EQ(text.find(" 20%"), std::string::npos) << text;  // before 3 s
  EXPECT_NE(text.find(" 30% (3/10 samples), 3 s, ETA 7 s"), std::string::npos)
      << text;
  EXPECT_NE(text.find("100% (10/10 samples)"), std::string::npos) << text;
  EXPECT_EQ(progress.lines(), 8);
  EXPECT_EQ(text.back(), '\n');
}

TEST(RunProgress, ShortRunsAndNoStreamWriteNothing) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  double now = 0.0;
  CountSamples next;
  RunProgress quick(
      next, 100, f, [&] { return now; }, 3.0, 1.0, 1);
  ClosedLoopSample sample;
  for (int k = 0; k < 100; ++k) {
    now += 0.01;  // 1 s in all
    quick.OnSample(sample);
  }
  quick.Finish();
  EXPECT_EQ(Written(f), "");
  std::fclose(f);
  RunProgress silent(
      next, 10, nullptr, [&] { return now += 10.0; }, 0.0, 0.0, 1);
  for (int k = 0; k < 10; ++k) silent.OnSample(sample);
  silent.Finish();
  EXPECT_EQ(silent.lines(), 0);
  EXPECT_EQ(next.count, 110);
}

}  // namespace
}  // namespace herdbench
