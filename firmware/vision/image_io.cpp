#include "vision/image_io.hpp"

#include <opencv2/imgcodecs.hpp>

#include "base/atomic_file.hpp"
#include "vision/color_space.hpp"
#include "vision/png_encoder.hpp"

namespace autochroma::vision {

base::Expected<hal::Frame> readImageAsFrame(const std::string& path) {
  const auto bytes = base::readFile(path);
  if (!bytes) return base::Error{bytes.error()};
  const cv::Mat raw(1, static_cast<int>(bytes.value().size()), CV_8U,
                    const_cast<char*>(bytes.value().data()));
  cv::Mat bgr;
  try {
    bgr = cv::imdecode(raw, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    return base::Error{path + ": cannot decode image: " + e.what()};
  }
  if (bgr.empty()) return base::Error{path + ": not an image OpenCV can decode (or truncated)"};
  hal::Frame frame(bgr.cols, bgr.rows);
  for (int y = 0; y < bgr.rows; ++y) {
    const uint8_t* src = bgr.ptr<uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x, src += 3) {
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
