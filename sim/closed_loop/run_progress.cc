// The progress line of long runs (sim/closed_loop/run_progress.h).
#include <herdbench/sim/closed_loop/run_progress.h>

#include <algorithm>
#include <chrono>
#include <utility>

namespace herdbench {

RunProgress::RunProgress(ClosedLoopObserver& next, long total_samples,
                         std::FILE* out, Clock clock, double first_after_s,
                         double every_s, int check_every)
    : next_(next),
      total_(std::max(1L, total_samples)),
      out_(out),
      clock_(std::move(clock)),
      start_(clock_()),
      next_at_(start_ + first_after_s),
      every_(every_s),
      check_every_(std::max(1, check_every)) {}

double RunProgress::SteadySeconds() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void RunProgress::OnSample(const ClosedLoopSample& sample) {
  next_.OnSample(sample);
  ++seen_;
  if (out_ == nullptr || seen_ % check_every_ != 0) return;
  const double now = clock_();
  if (now < next_at_) return;
  next_at_ = now + every_;
  const long done = std::min(seen_, total_);
  const double elapsed = now - start_;
  const double fraction = static_cast<double>(done) / total_;
  const double eta = fraction > 0 ? elapsed * (1.0 / fraction - 1.0) : 0.0;
  std::fprintf(out_,
               "\rherdbench simulate: %3.0f%% (%ld/%ld samples), %.0f s, ETA "
               "%.0f s  ",
               100.0 * fraction, done, total_, elapsed, eta);
  std::fflush(out_);
  ++lines_;
  open_ = true;
}

void RunProgress::Finish() {
  if (!open_) return;
  std::fprintf(out_, "\n");
  std::fflush(out_);
  open_ = false;
}

}  // namespace herdbench
