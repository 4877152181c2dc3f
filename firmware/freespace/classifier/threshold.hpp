// Θ of eqs. 5 and 7: "0 <= Θ <= 1 is a threshold which can be adjusted to
// trade off between correct classifications and false positives".
//
// A validated value type, so a bad Θ is refused once, where it is made, and
// the per-pixel paths take it without checking again.
#pragma once

#include <string_view>

#include "base/expected.hpp"

namespace autochroma::freespace {

class Threshold {
 public:
  // Refuses NaN and values outside [0, 1]; the message names `field`.
  static base::Expected<Threshold> make(double theta, std::string_view field = "theta");

  double value() const { return theta_; }

 private:
  explicit Threshold(double theta) : theta_(theta) {}
  double theta_;
};

}  // namespace autochroma::freespace
