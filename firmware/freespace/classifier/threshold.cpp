#include "freespace/classifier/threshold.hpp"

#include <string>

namespace autochroma::freespace {

base::Expected<Threshold> Threshold::make(double theta, std::string_view field) {
  // Written so that NaN fails too.
  if (!(theta >= 0.0 && theta <= 1.0)) {
    return base::Error{std::string(field) + ": " + std::to_string(theta) + " is outside [0, 1]"};
  }
  return Threshold(theta);
}

}  // namespace autochroma::freespace
