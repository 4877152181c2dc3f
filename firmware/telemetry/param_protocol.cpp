#include "telemetry/param_protocol.hpp"

#include "telemetry/param_file.hpp"
#include "wire/mav_constants.hpp"

namespace autochroma::telemetry {
namespace {

link::StatusText errorText(const std::string& text) {
  return {.severity = wire::mav::kSeverityError, .text = text, .id = 0, .chunk_seq = 0};
}

}  // namespace

bool ParamProtocol::addressedToUs(uint8_t target_system, uint8_t target_component) const {
  return (target_system == sysid_ || target_system == wire::mav::kBroadcast) &&
         (target_component == compid_ || target_component == wire::mav::kBroadcast);
}

link::ParamValue ParamProtocol::valueMessage(size_t index) const {
  const wire::ParamSpec& s = table_.spec(index);
  return {.param_id = s.name,
          .param_value = wire::encodeParamValue(s.type, table_.value(index)),
          .param_type = wire::mavParamType(s.type),
          .param_count = static_cast<uint16_t>(table_.size()),
          .param_index = static_cast<uint16_t>(index)};
}

bool ParamProtocol::handle(const link::FrameView& frame, ParamReplies& out) {
  switch (frame.msgid()) {
    case link::ParamRequestList::kId: {
      const auto m = link::decodeMessage<link::ParamRequestList>(frame).value();
      if (!addressedToUs(m.target_system, m.target_component)) return false;
      ++stats_.list_requests;
      for (size_t i = 0; i < table_.size(); ++i)
        out.values.push_back(valueMessage(i));
      return true;
    }
    case link::ParamRequestRead::kId: {
      const auto m = link::decodeMessage<link::ParamRequestRead>(frame).value();
      if (!addressedToUs(m.target_system, m.target_component)) return false;
      ++stats_.read_requests;
      if (m.param_index >= 0) {
        if (static_cast<size_t>(m.param_index) < table_.size()) {
          out.values.push_back(valueMessage(static_cast<size_t>(m.param_index)));
        } else {
          out.texts.push_back(
              errorText("PARAM_REQUEST_READ: no index " + std::to_string(m.param_index)));
        }
      } else if (const auto index = table_.find(m.param_id)) {
        out.values.push_back(valueMessage(*index));
      } else {
        out.texts.push_back(errorText("PARAM_REQUEST_READ: unknown " + m.param_id));
      }
      return true;
    }
    case link::ParamSet::kId: {
      const auto m = link::decodeMessage<link::ParamSet>(frame).value();
      if (!addressedToUs(m.target_system, m.target_component)) return false;
      handleSet(m, frame.authenticated(), out);
      return true;
    }
    default:
      return false;
  }
}

void ParamProtocol::handleSet(const link::ParamSet& set, bool authenticated, ParamReplies& out) {
  const auto index = table_.find(set.param_id);
  if (require_signed_ && !authenticated) {
    ++stats_.unsigned_sets_refused;
    out.texts.push_back(errorText("PARAM_SET " + set.param_id + " refused: not signed"));
    if (index) out.values.push_back(valueMessage(*index));
    return;
  }
  if (!index) {
    ++stats_.sets_rejected;
    out.texts.push_back(errorText("PARAM_SET: unknown " + set.param_id));
    return;
  }
  const wire::ParamSpec& spec = table_.spec(*index);
  if (set.param_type != wire::mavParamType(spec.type)) {
    ++stats_.sets_rejected;
    out.texts.push_back(errorText("PARAM_SET " + spec.name + ": type " +
                                  std::to_string(set.param_type) + ", expected " +
                                  std::to_string(wire::mavParamType(spec.type))));
  } else if (auto ok = table_.set(*index, wire::decodeParamValue(spec.type, set.param_value));
             !ok) {
    ++stats_.sets_rejected;
    out.texts.push_back(errorText(ok.error()));
  } else {
    ++stats_.sets_accepted;
    if (!persist_path_.empty()) {
      if (auto saved = saveParamFile(table_, persist_path_); !saved) {
        out.texts.push_back(errorText("PARAM_SET " + spec.name + " not saved: " + saved.error()));
      }
    }
  }
  out.values.push_back(valueMessage(*index));
}

}  // namespace autochroma::telemetry
