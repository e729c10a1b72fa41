// The reference implementations (static, sinusoid, waypoints).
#include <cmath>
#include <stdexcept>
#include <utility>

#include <herdbench/models/dimension.h>
#include <herdbench/models/sinusoid_reference.h>
#include <herdbench/models/static_reference.h>
#include <herdbench/models/waypoint_reference.h>

namespace herdbench {
namespace {

void Fill(double* out, int size, double value) {
  if (out == nullptr) return;
  for (int k = 0; k < size; ++k) out[k] = value;
}

}  // namespace

StaticReference::StaticReference(std::vector<double> targets)
    : targets_(std::move(targets)) {}

int StaticReference::num_evaders() const {
  return static_cast<int>(targets_.size()) / kDim;
}

void StaticReference::Evaluate(double, double* position, double* velocity,
                               double* acceleration) const {
  if (position != nullptr) {
    for (size_t k = 0; k < targets_.size(); ++k) position[k] = targets_[k];
  }
  const int size = static_cast<int>(targets_.size());
  Fill(velocity, size, 0.0);
  Fill(acceleration, size, 0.0);
}

SinusoidReference::SinusoidReference(std::vector<Track> tracks)
    : tracks_(std::move(tracks)) {}

void SinusoidReference::Evaluate(double t, double* position, double* velocity,
                                 double* acceleration) const {
  const int size = kDim * num_evaders();
  Fill(position, size, 0.0);
  Fill(velocity, size, 0.0);
  Fill(acceleration, size, 0.0);
  for (int j = 0; j < num_evaders(); ++j) {
    const Track& tr = tracks_[j];
    const bool moving = t > tr.hold;
    const double tm = moving ? t - tr.hold : 0.0;
    const double arg = tr.frequency * tm + tr.phase;
    double* p = position ? position + kDim * j : nullptr;
    double* v = velocity ? velocity + kDim * j : nullptr;
    double* a = acceleration ? acceleration + kDim * j : nullptr;
    if (p) {
      p[0] = tr.start[0] + tr.speed * tm;
      p[1] = tr.start[1] + tr.amplitude * (std::sin(arg) - std::sin(tr.phase));
    }
    if (!moving) continue;  // holding: zero derivatives
    if (v) {
      v[0] = tr.speed;
      v[1] = tr.amplitude * tr.frequency * std::cos(arg);
    }
    if (a) {
      a[1] = -tr.amplitude * tr.frequency * tr.frequency * std::sin(arg);
    }
  }
}

WaypointReference::WaypointReference(std::vector<Waypoint> waypoints)
    : waypoints_(std::move(waypoints)) {
  if (waypoints_.empty()) {
    throw std::invalid_argument("waypoints: expected at least one waypoint");
  }
  for (size_t k = 1; k < waypoints_.size(); ++k) {
    if (!(waypoints_[k].time > waypoints_[k - 1].time)) {
      throw std::invalid_argument(
          "waypoints: times must be strictly increasing");
    }
    if (waypoints_[k].targets.size() != waypoints_[0].targets.size()) {
      throw std::invalid_argument(
          "waypoints: every waypoint needs the same number of targets");
    }
  }
}

int WaypointReference::num_evaders() const {
  return static_cast<int>(waypoints_.front().targets.size()) / kDim;
}

void WaypointReference::Evaluate(double t, double* position, double* velocity,
                                 double* acceleration) const {
  const Waypoint* active = &waypoints_.front();
  for (const Waypoint& w : waypoints_) {
    if (w.time <= t) active = &w;
  }
  if (position != nullptr) {
    for (size_t k = 0; k < active->targets.size(); ++k) {
      position[k] = active->targets[k];
    }
  }
  const int size = static_cast<int>(active->targets.size());
  Fill(velocity, size, 0.0);
  Fill(acceleration, size, 0.0);
}

}  // namespace herdbench
