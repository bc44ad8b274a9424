// A piecewise-linear function of time with its first and second integrals from t = 0, exact
// (piecewise quadratic and cubic). Held constant before the first and after the last knot.
// Used for prescribed profiles such as a vehicle's acceleration; evaluation does not allocate.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace allmin {

template <class T>
class PiecewiseLinear {
 public:
  PiecewiseLinear() = default;
  // Knot times must be strictly increasing.
  PiecewiseLinear(std::vector<double> times, std::vector<T> values)
      : t_(std::move(times)), y_(std::move(values)) {
    if (t_.empty() || t_.size() != y_.size()) {
      throw std::invalid_argument("piecewise-linear profile needs matching, non-empty knots");
    }
    for (size_t i = 1; i < t_.size(); ++i) {
      if (!(t_[i] > t_[i - 1])) throw std::invalid_argument("knot times must increase");
    }
    // Integrals at the knots, measured from t = 0 (which may lie anywhere): up to the first
    // knot the function is the constant y_0.
    i1_.resize(t_.size());
    i2_.resize(t_.size());
    i1_[0] = y_[0] * t_[0];
    i2_[0] = y_[0] * (t_[0] * t_[0] / 2);
    for (size_t i = 1; i < t_.size(); ++i) {
      const double h = t_[i] - t_[i - 1];
      i2_[i] = i2_[i - 1] + i1_[i - 1] * h + (y_[i - 1] * (h * h / 3) + y_[i] * (h * h / 6));
      i1_[i] = i1_[i - 1] + (y_[i - 1] + y_[i]) * (h / 2);
    }
  }

  // The knot times: where value() may have a kink (the breakpoints of an integration).
  const std::vector<double>& times() const { return t_; }

  T value(double t) const {
    if (t <= t_.front()) return y_.front();
    if (t >= t_.back()) return y_.back();
    const size_t i = segment(t);
    const double s = (t - t_[i]) / (t_[i + 1] - t_[i]);
    return y_[i] * (1 - s) + y_[i + 1] * s;
  }

  // Integral of value() from 0 to t.
  T integral(double t) const {
    if (t <= t_.front()) return i1_.front() + y_.front() * (t - t_.front());
    if (t >= t_.back()) return i1_.back() + y_.back() * (t - t_.back());
    const size_t i = segment(t);
    const double u = t - t_[i], h = t_[i + 1] - t_[i];
    const T slope = (y_[i + 1] - y_[i]) * (1 / h);
    return i1_[i] + y_[i] * u + slope * (u * u / 2);
  }

  // Double integral of value() from 0 to t.
  T double_integral(double t) const {
    if (t <= t_.front()) {
      const double u = t - t_.front();
      return i2_.front() + i1_.front() * u + y_.front() * (u * u / 2);
    }
    if (t >= t_.back()) {
      const double u = t - t_.back();
      return i2_.back() + i1_.back() * u + y_.back() * (u * u / 2);
    }
    const size_t i = segment(t);
    const double u = t - t_[i], h = t_[i + 1] - t_[i];
    const T slope = (y_[i + 1] - y_[i]) * (1 / h);
    return i2_[i] + i1_[i] * u + y_[i] * (u * u / 2) + slope * (u * u * u / 6);
  }

 private:
  size_t segment(double t) const {
    return static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  }

  std::vector<double> t_;
  std::vector<T> y_;
  std::vector<T> i1_, i2_;
};

}  // namespace allmin
