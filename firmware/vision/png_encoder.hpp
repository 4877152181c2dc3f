// A PNG encoder of our own (PNG, ISO/IEC 15948: signature, IHDR, one IDAT of
// zlib-deflated scanlines, IEND; every chunk with its CRC-32), for the
// pictures the firmware writes.
//
// Why not cv::imencode: OpenCV's codec table is built on first use and, in
// Debian's build, registers every GDAL driver with it (GDALAllRegister) and
// maps GDCM's DICOM dictionaries: about 10 MB of resident memory to write a
// PNG, on a robot whose budget is 64 MB. zlib is already in the process
// (protobuf links it). Reading images still goes through OpenCV.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::vision {

enum class PngColor : uint8_t {
  kGray = 0,  // one byte a pixel
  kRgb = 2,   // three bytes a pixel, R G B
};

// `pixels` row-major, packed: width * height * (1 or 3) bytes. Each row is
// filtered with Sub (the difference from the pixel to its left), which
// suits both photographs and flat label images.
base::Expected<std::vector<uint8_t>> encodePng(int width, int height, PngColor color,
                                               std::span<const uint8_t> pixels);

}  // namespace autochroma::vision
