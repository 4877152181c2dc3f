#include "vision/image_io.hpp"

#include "base/atomic_file.hpp"
#include "opencv_io/opencv_io.hpp"
#include "vision/color_space.hpp"
#include "vision/png_encoder.hpp"

namespace autochroma::vision {

base::Expected<hal::Frame> readImageAsFrame(const std::string& path) {
  const auto bytes = base::readFile(path);
  if (!bytes) return base::Error{bytes.error()};
  const auto bgr = opencv_io::decode(bytes.value(), opencv_io::ReadMode::kColor);
  if (!bgr) return base::Error{path + ": " + bgr.error()};
  const opencv_io::Image& image = bgr.value();
  hal::Frame frame(image.width, image.height);
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* src = image.pixels.data() + static_cast<size_t>(y) * image.width * 3;
    for (int x = 0; x < image.width; ++x, src += 3) {
      const Color3 ycbcr = rgbToYcbcr(Color3{{src[2], src[1], src[0]}});
      uint8_t* dst = frame.pixel(x, y);
      dst[0] = ycbcr[0];
      dst[1] = ycbcr[1];
      dst[2] = ycbcr[2];
    }
  }
  return frame;
}

base::Status writePng(const RgbImage& image, const std::string& path) {
  auto png = encodePng(image.width, image.height, PngColor::kRgb, image.rgb);
  if (!png) return base::Error{path + ": " + png.error()};
  return base::writeFileAtomically(path, png.value());
}

}  // namespace autochroma::vision
