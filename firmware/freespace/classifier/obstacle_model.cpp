#include "freespace/classifier/obstacle_model.hpp"

#include <string>

namespace autochroma::freespace {

PixelClass decideClass(double p_free, double p_obstacle, double unknown_floor) {
  if (p_free < unknown_floor && p_obstacle < unknown_floor) return PixelClass::kUnknown;
  return p_free > p_obstacle ? PixelClass::kFree : PixelClass::kObstacle;
}

FreeObstacleClassifier::FreeObstacleClassifier(PixelClassifier free_model,
                                               PixelClassifier obstacle_model, Threshold floor)
    : free_(std::move(free_model)), obstacle_(std::move(obstacle_model)), floor_(floor) {}

base::Expected<FreeObstacleClassifier> FreeObstacleClassifier::make(PixelClassifier free_model,
                                                                    PixelClassifier obstacle_model,
                                                                    Threshold unknown_floor) {
  if (free_model.index() != obstacle_model.index()) {
    return base::Error{"obstacle_model: a " + std::string(kindName(obstacle_model)) +
                       " classifier, the free model is " + std::string(kindName(free_model))};
  }
  if (space(free_model) != space(obstacle_model)) {
    return base::Error{"obstacle_model: colour space " + std::string(name(space(obstacle_model))) +
                       ", the free model's is " + std::string(name(space(free_model)))};
  }
  const auto* hf = std::get_if<HistogramClassifier>(&free_model);
  const auto* ho = std::get_if<HistogramClassifier>(&obstacle_model);
  if (hf != nullptr && ho != nullptr && hf->binsPerChannel() != ho->binsPerChannel()) {
    return base::Error{"obstacle_model: " + std::to_string(ho->binsPerChannel()) +
                       " bins a channel, the free model has " +
                       std::to_string(hf->binsPerChannel())};
  }
  return FreeObstacleClassifier(std::move(free_model), std::move(obstacle_model), unknown_floor);
}

PixelClass FreeObstacleClassifier::classify(Rgb rgb) const {
  return decideClass(probability(free_, rgb), probability(obstacle_, rgb), floor_.value());
}

ClassTable compileClassTable(const FreeObstacleClassifier& classifier) {
  ClassTable table;
  table.cells.resize(kLutCells);
  for (uint32_t i = 0; i < kLutCells; ++i)
    table.cells[i] = static_cast<uint8_t>(classifier.classify(lutCellRgb(i)));
  return table;
}

base::Status classifyImage(const ClassTable& table, const uint8_t* ycbcr, int width, int height,
                           size_t stride_bytes, std::span<uint8_t> classes) {
  return lookupImage(table.cells, ycbcr, width, height, stride_bytes, classes);
}

base::Status classifyImage(const ClassTable& table, const hal::FrameView& frame,
                           std::span<uint8_t> classes) {
  return lookupImage(table.cells, frame.data, frame.width_px, frame.height_px, frame.stride_bytes,
                     classes);
}

}  // namespace autochroma::freespace
