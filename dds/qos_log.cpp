#include "dds/qos_log.hpp"

#include <sstream>

namespace uavsim::dds {

using namespace eprosima::fastdds::dds;

namespace {

std::string Seconds(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return "inf";
  std::ostringstream s;
  s << d.seconds + d.nanosec * 1e-9 << "s";
  return s.str();
}

const char* Name(ReliabilityQosPolicyKind k) { return k == RELIABLE_RELIABILITY_QOS ? "RELIABLE" : "BEST_EFFORT"; }
const char* Name(DurabilityQosPolicyKind k) {
  switch (k) {
    case VOLATILE_DURABILITY_QOS: return "VOLATILE";
    case TRANSIENT_LOCAL_DURABILITY_QOS: return "TRANSIENT_LOCAL";
    case TRANSIENT_DURABILITY_QOS: return "TRANSIENT";
    default: return "PERSISTENT";
  }
}
const char* Name(LivelinessQosPolicyKind k) {
  switch (k) {
    case AUTOMATIC_LIVELINESS_QOS: return "AUTOMATIC";
    case MANUAL_BY_PARTICIPANT_LIVELINESS_QOS: return "MANUAL_BY_PARTICIPANT";
    default: return "MANUAL_BY_TOPIC";
  }
}

template <typename Q>
std::string Endpoint(const Q& q) {
  std::ostringstream s;
  s << Name(q.reliability().kind) << " " << Name(q.durability().kind) << " "
    << (q.history().kind == KEEP_ALL_HISTORY_QOS ? "KEEP_ALL" : "KEEP_LAST") << " depth " << q.history().depth
    << " limits " << q.resource_limits().max_samples << "/" << q.resource_limits().max_instances << "/"
    << q.resource_limits().max_samples_per_instance << " liveliness " << Name(q.liveliness().kind) << " "
    << Seconds(q.liveliness().lease_duration);
  return s.str();
}

}  // namespace

std::string DescribeParticipantQos(const DomainParticipantQos& qos) {
  const auto& d = qos.wire_protocol().builtin.discovery_config;
  std::ostringstream s;
  s << "lease " << Seconds(d.leaseDuration) << " announce " << Seconds(d.leaseDuration_announcementperiod)
    << " initial " << d.initial_announcements.count << "x" << Seconds(d.initial_announcements.period);
  return s.str();
}

std::string DescribeWriterQos(const DataWriterQos& qos) {
  const auto& r = qos.reliable_writer_qos();
  return Endpoint(qos) + " heartbeat " + Seconds(r.times.heartbeatPeriod) +
         (r.disable_heartbeat_piggyback ? " no-piggyback" : "");
}
std::string DescribeReaderQos(const DataReaderQos& qos) { return Endpoint(qos); }

}  // namespace uavsim::dds
