// validate(): the semantic rules (rules_impl.hpp) over a whole message.
#include "internal.hpp"
#include "walk.hpp"

namespace cpm::detail {
namespace rules {

void check_message(const v1::CPM& m, Sink& sink) {
  uper::Path root;
  if (m.header.protocolVersion != 1)
    sink.error(root, "header.protocolVersion", "must be 1 in a TR 103 562 CPM (decoders pick the version from it)",
               Code::ConstraintViolation);
  if (m.header.messageID != kMessageIdCpm)
    sink.warn(root, "header.messageID", "messageID " + std::to_string(m.header.messageID) + " is not cpm(14)");
}

void check_message(const v2::CollectivePerceptionMessage& m, Sink& sink) {
  uper::Path root;
  if (m.header.protocolVersion != 2)
    sink.error(root, "header.protocolVersion", "must be 2 (WITH COMPONENTS constraint of CollectivePerceptionMessage)");
  if (m.header.messageId != kMessageIdCpm)
    sink.warn(root, "header.messageId", "messageId " + std::to_string(m.header.messageId) + " is not cpm(14)");
  // The containerData type must be the one its containerId names.
  for (std::size_t i = 0; i < m.payload.cpmContainers.size(); ++i) {
    auto& c = m.payload.cpmContainers[i];
    std::size_t want = c.containerId >= 1 && c.containerId <= 5 ? static_cast<std::size_t>(c.containerId - 1) : 5;
    if (c.containerData.index() != want)
      sink.error(root, "payload.cpmContainers[" + std::to_string(i) + "].containerData",
                 "does not hold the container that containerId " + std::to_string(c.containerId) + " names",
                 Code::MismatchedOpenType);
  }
}

}  // namespace rules

void validate_v1(const v1::CPM& m, Diagnostics& out) {
  rules::Sink sink{out};
  rules::check_message(m, sink);
  rules::V1Rules r{sink};
  uper::Path root;
  walk::walk<v1::schema::CPM>(m, root, r);
}

void validate_v2(const v2::CollectivePerceptionMessage& m, Diagnostics& out, bool cdd4, bool* breaks_cdd4_rules) {
  rules::Sink sink{out};
  rules::check_message(m, sink);
  rules::V2Rules r{sink, cdd4, breaks_cdd4_rules};
  uper::Path root;
  root.cdd4 = cdd4;
  walk::walk<v2::schema::CollectivePerceptionMessage>(m, root, r);
}

}  // namespace cpm::detail
