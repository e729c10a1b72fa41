#pragma once

#include <vector>

#include <herdbench/models/reference.h>

namespace herdbench {

/// Constant velocity along the first axis plus a sinusoid along the second,
/// the time-varying reference of the paper's Fig. 4:
///   dx*_j/dt = v_j,   dy*_j/dt = A_j w_j cos(w_j t + phi_j)
/// integrated from start_j:
///   x*_j(t) = x0_j + v_j t,   y*_j(t) = y0_j + A_j (sin(w_j t + phi_j) - sin phi_j).
/// A track with hold_j > 0 stays at its start (zero derivatives) until
/// t = hold_j and then moves as above with t replaced by t - hold_j.
/// The paper uses A_j = 0.5 and phi_j = 2 pi / j (j = 1..m). Further axes
/// (kDim > 2) stay at their start value.
class SinusoidReference final : public Reference {
 public:
  struct Track {
    double start[2] = {0.0, 0.0};  ///< x0_j, y0_j
    double speed = 0.0;            ///< v_j (m/s)
    double frequency = 0.0;        ///< w_j (rad/s)
    double amplitude = 0.5;        ///< A_j (m)
    double phase = 0.0;            ///< phi_j (rad)
    double hold = 0.0;             ///< s at the start before moving
  };
  explicit SinusoidReference(std::vector<Track> tracks);
  int num_evaders() const override { return static_cast<int>(tracks_.size()); }
  std::string_view type() const override { return "sinusoid"; }
  void Evaluate(double t, double* position, double* velocity,
                double* acceleration) const override;
  const std::vector<Track>& tracks() const { return tracks_; }

 private:
  std::vector<Track> tracks_;
};

}  // namespace herdbench
