// Writing a calibration into a robot description the way a person would:
// only the text of `camera { intrinsics { ... } }` changes (it is added
// before the camera block's closing brace when there is none); every other
// byte of the file, its comments and layout, stays as the user wrote it.
// Re-printing the whole message would lose every comment.
#pragma once

#include <string>
#include <string_view>

#include "base/expected.hpp"
#include "calibration/camera_calibration.hpp"

namespace autochroma::calibration {

// The intrinsics block's lines (without indentation): "fx_px: 612.3", ...,
// "note: \"...\"".
std::string intrinsicsFields(const CameraCalibration& c, const std::string& note);

// `text` with its top-level camera block's intrinsics replaced by `fields`
// (one field a line, indented to match). Fails, naming `source`, when there
// is no top-level camera block or its braces do not close.
base::Expected<std::string> spliceIntrinsics(std::string_view text, const std::string& source,
                                             const std::string& fields);

// The whole of `autochroma calibrate --robot FILE`: splice, re-parse the
// result as a robot description (robot_file::parseRobot, so every check
// runs), and only then replace the file, atomically. On any error the file
// is untouched and the message says why.
base::Status writeIntrinsicsInto(const std::string& robot_path, const CameraCalibration& c,
                                 const std::string& note);

}  // namespace autochroma::calibration
