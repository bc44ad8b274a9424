// The accepted history of the muscle signals l_CE(t) and dl_CE(t) for delayed feedback
// (controllers/controller.hpp). Samples are appended once per accepted integrator step, never
// from trial (Newton or Runge-Kutta stage) evaluations, so a delayed read is a function of the
// accepted solution only. Between samples, l_CE is the cubic Hermite interpolant of
// (t, l_CE, dl_CE) (dl_CE is l_CE's time derivative, so it is fourth-order accurate) and dl_CE
// its derivative; before the first sample both hold their first values; after the last sample
// (only reached by trial evaluations when steps exceed the delay) they hold the last values.
// A ring buffer, grown (doubling) only while the delay window holds more steps than it has
// room for: no allocation per step in steady state.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace allmin {

class DelayBuffer {
 public:
  // `signals` values per sample (the muscles), keeping at least `window` seconds of history.
  DelayBuffer(int signals = 0, double window = 0, int capacity = 256);

  int signals() const { return signals_; }
  double window() const { return window_; }
  int size() const { return count_; }
  double first_time() const;
  double last_time() const;

  // Drops the history and starts it with one sample.
  void restart(double t, const double* value, const double* rate);
  // Appends an accepted sample at t > last_time(); drops the samples older than
  // last_time() - window that no read can need.
  void append(double t, const double* value, const double* rate);
  // The interpolated value and rate of every signal at time s.
  void read(double s, Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::VectorXd> rate) const;

 private:
  int slot(int i) const { return (head_ + i) % capacity_; }  // i-th oldest sample
  const double* value_at(int i) const { return &values_[static_cast<size_t>(slot(i)) * signals_]; }
  const double* rate_at(int i) const { return &rates_[static_cast<size_t>(slot(i)) * signals_]; }
  void grow();

  int signals_ = 0, capacity_ = 0, head_ = 0, count_ = 0;
  double window_ = 0;
  std::vector<double> times_, values_, rates_;
};

}  // namespace allmin
