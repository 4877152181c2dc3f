// A segmented frame as a telemetry thumbnail and back: vision::LabelImage
// over the wire codec (proto/wire/image_messages.hpp), for the firmware that
// sends it and the ground station that shows it.
#pragma once

#include "base/expected.hpp"
#include "telemetry.pb.h"
#include "vision/label_image.hpp"

namespace autochroma::vision {

// Nearest neighbour (a label image must not be averaged), at most `max_width`
// wide; LABEL_RLE8.
telemetry::ImageThumbnail segmentedThumbnail(const LabelImage& labels, int max_width);
base::Expected<LabelImage> labelsFromThumbnail(const telemetry::ImageThumbnail& thumbnail);

}  // namespace autochroma::vision
