#include "robot/robot_file.hpp"

#include "base/atomic_file.hpp"
#include "world/parse.hpp"

namespace autochroma::robot_file {

base::Expected<robot::Robot> parseRobot(std::string_view text, const std::string& source) {
  robot::Robot r;
  if (std::string error = planning::detail::parseText(text, source, &r); !error.empty())
    return base::Error{std::move(error)};
  if (const std::string problem = firstProblem(r); !problem.empty())
    return base::Error{source + ": " + problem};
  return r;
}

base::Expected<robot::Robot> loadRobot(const std::string& path) {
  const auto text = base::readFile(path);
  if (!text) return base::Error{text.error()};
  return parseRobot(text.value(), path);
}

}  // namespace autochroma::robot_file
