#pragma once

// A progress line for long closed-loop runs (`herdbench simulate`): a
// ClosedLoopObserver that passes every sample on to another observer and
// now and then writes "herdbench simulate: 37% (740/2000 samples), 12 s,
// ETA 20 s" to a stream (docs/failure_behaviour.md, "Runs that go wrong").

#include <cstdio>
#include <functional>

#include <herdbench/sim/closed_loop/closed_loop_simulator.h>

namespace herdbench {

class RunProgress : public ClosedLoopObserver {
 public:
  /// Seconds since some fixed start (a steady clock).
  using Clock = std::function<double()>;

  /// The first line is written once `first_after_s` seconds have passed
  /// since construction, the next ones at least `every_s` apart; each
  /// replaces the previous one (carriage return) and Finish() ends the
  /// line. `out` null: nothing is written (samples are still passed on).
  /// The clock is read once every `check_every` samples only.
  RunProgress(ClosedLoopObserver& next, long total_samples, std::FILE* out,
              Clock clock, double first_after_s = 3.0, double every_s = 1.0,
              int check_every = 64);

  void OnSample(const ClosedLoopSample& sample) override;
  /// Ends the progress line if one was written (idempotent).
  void Finish();
  /// Lines written so far.
  int lines() const { return lines_; }

  /// The steady clock of the process, in seconds.
  static double SteadySeconds();

 private:
  ClosedLoopObserver& next_;
  long total_;
  std::FILE* out_;
  Clock clock_;
  double start_, next_at_, every_;
  int check_every_;
  long seen_ = 0;
  int lines_ = 0;
  bool open_ = false;
};

}  // namespace herdbench
