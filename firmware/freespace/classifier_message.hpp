// One fitted pixel classifier (a colour histogram or a mixture) as the
// models.FreeSpaceModel.Classifier message a model file and telemetry carry,
// and back. The trainer's toMessage/fromMessage wrap the whole model.
#pragma once

#include <string>

#include "base/expected.hpp"
#include "freespace/classifier/pixel_classifier.hpp"
#include "models.pb.h"

namespace autochroma::freespace {

models::FreeSpaceModel::Classifier classifierMessage(const PixelClassifier& classifier);

// Checks every count and size against the message's own header; errors name
// the field below `field` ("free.histogram.bin_index[3]: ...").
base::Expected<PixelClassifier> classifierOf(const models::FreeSpaceModel::Classifier& message,
                                             const std::string& field);

}  // namespace autochroma::freespace
