#include "allmin/controllers/delay_buffer.hpp"

#include <algorithm>
#include <stdexcept>

namespace allmin {

DelayBuffer::DelayBuffer(int signals, double window, int capacity)
    : signals_(signals), capacity_(std::max(capacity, 2)), window_(window) {
  times_.resize(capacity_);
  values_.resize(static_cast<size_t>(capacity_) * signals_);
  rates_.resize(static_cast<size_t>(capacity_) * signals_);
}

double DelayBuffer::first_time() const {
  return times_[slot(0)];
}

double DelayBuffer::last_time() const {
  return times_[slot(count_ - 1)];
}

void DelayBuffer::restart(double t, const double* value, const double* rate) {
  head_ = 0;
  count_ = 0;
  append(t, value, rate);
}

void DelayBuffer::append(double t, const double* value, const double* rate) {
  if (count_ > 0 && !(t > last_time())) {
    throw std::logic_error("DelayBuffer::append: times must increase");
  }
  // Reads come at s = t' - delay (delay <= window) from evaluations at t' after the previous
  // sample (an output time may lie before the newest one): keep the newest sample at or
  // before last_time() - window, where the segment holding the earliest such s starts.
  const double oldest_read = count_ > 0 ? last_time() - window_ : t;
  while (count_ >= 2 && times_[slot(1)] <= oldest_read) {
    head_ = slot(1);
    --count_;
  }
  if (count_ == capacity_) grow();
  const int s = slot(count_);
  times_[s] = t;
  std::copy(value, value + signals_, &values_[static_cast<size_t>(s) * signals_]);
  std::copy(rate, rate + signals_, &rates_[static_cast<size_t>(s) * signals_]);
  ++count_;
}

void DelayBuffer::grow() {
  const int capacity = 2 * capacity_;
  std::vector<double> times(capacity), values(static_cast<size_t>(capacity) * signals_),
      rates(static_cast<size_t>(capacity) * signals_);
  for (int i = 0; i < count_; ++i) {
    times[i] = times_[slot(i)];
    std::copy(value_at(i), value_at(i) + signals_, &values[static_cast<size_t>(i) * signals_]);
    std::copy(rate_at(i), rate_at(i) + signals_, &rates[static_cast<size_t>(i) * signals_]);
  }
  times_.swap(times), values_.swap(values), rates_.swap(rates);
  capacity_ = capacity;
  head_ = 0;
}

void DelayBuffer::read(double s, Eigen::Ref<Eigen::VectorXd> value,
                       Eigen::Ref<Eigen::VectorXd> rate) const {
  if (count_ == 0) throw std::logic_error("DelayBuffer::read before restart");
  const auto hold = [&](int i) {
    value = Eigen::Map<const Eigen::VectorXd>(value_at(i), signals_);
    rate = Eigen::Map<const Eigen::VectorXd>(rate_at(i), signals_);
  };
  if (s <= first_time()) return hold(0);
  if (s >= last_time()) return hold(count_ - 1);
  // The segment [t_a, t_b] holding s: binary search over the ring's logical order.
  int lo = 0, hi = count_ - 1;  // times_[lo] < s < times_[hi]
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    (times_[slot(mid)] <= s ? lo : hi) = mid;
  }
  const double ta = times_[slot(lo)], h = times_[slot(hi)] - ta;
  const double x = (s - ta) / h, x2 = x * x, x3 = x2 * x;
  // Cubic Hermite basis and its derivative (per unit of x).
  const double h00 = 2 * x3 - 3 * x2 + 1, h10 = x3 - 2 * x2 + x, h01 = -2 * x3 + 3 * x2,
               h11 = x3 - x2;
  const double d00 = 6 * x2 - 6 * x, d10 = 3 * x2 - 4 * x + 1, d11 = 3 * x2 - 2 * x;
  const double *ya = value_at(lo), *yb = value_at(hi), *ma = rate_at(lo), *mb = rate_at(hi);
  for (int k = 0; k < signals_; ++k) {
    value[k] = h00 * ya[k] + h10 * h * ma[k] + h01 * yb[k] + h11 * h * mb[k];
    rate[k] = d00 * (ya[k] - yb[k]) / h + d10 * ma[k] + d11 * mb[k];
  }
}

}  // namespace allmin
