#include "app/log_survey.hpp"

namespace autochroma::app {

namespace hl = hal_log;

base::Expected<LogSurvey> surveyLog(const std::string& path) {
  auto opened = hl::LogReader::open(path);
  if (!opened) return base::Error{opened.error()};
  hl::LogReader& reader = opened.value();
  LogSurvey survey;
  hl::RecordPlace place;
  while (const hl::Record* r = reader.next(&place)) {
    const hl::RecordType type = hl::typeOf(*r);
    const std::string where = path + ": record " + std::to_string(place.index) +
                              " (chunk at byte " + std::to_string(place.chunk_offset) + ")";
    if (type == hl::RecordType::kHeader) {
      RecordedRun run;
      run.header_index = place.index;
      run.header_offset = place.chunk_offset;
      if (!run.header.ParseFromString(std::get<hl::Header>(r->body).message))
        return base::Error{where + ": header: not a RecordHeader message"};
      survey.runs.push_back(std::move(run));
    } else if (survey.runs.empty()) {
      return base::Error{where + ": " + hl::typeName(type) + " before any run's header"};
    }
    RecordedRun& run = survey.runs.back();
    run.end_index = place.index + 1;
    switch (type) {
      case hl::RecordType::kCameraGrab:
        run.frames += std::get<hl::CameraGrab>(r->body).frame ? 1 : 0;
        break;
      case hl::RecordType::kEndCycle:
        ++run.cycles;
        run.whole_cycles_end = place.index + 1;
        break;
      case hl::RecordType::kStopRequest:
        run.stop_requested = true;
        break;
      case hl::RecordType::kCommand:
        ++run.commands;
        break;
      case hl::RecordType::kRunEnd:
        if (!run.end.ParseFromString(std::get<hl::RunEnd>(r->body).message))
          return base::Error{where + ": run end: not a RecordRunEnd message"};
        run.has_end = true;
        break;
      default:
        break;
    }
  }
  survey.stop = reader.stop();
  survey.stop_message = reader.stopMessage();
  survey.records = reader.recordsRead();
  survey.chunks = reader.chunksRead();
  survey.bytes = reader.inputSize();
  return survey;
}

}  // namespace autochroma::app
