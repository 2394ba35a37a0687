// A DomainParticipant created from the "uavsim.participant" XML profile, with
// one publisher and one subscriber, and the topics of uavsim registered on
// demand. RAII: the destructor deletes every contained entity, then the
// participant (peers see a clean leave within milliseconds).
// Call LoadProfiles() first; construction throws DdsError on any failure.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/logger.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "dds/node_options.hpp"

namespace uavsim::dds {

// Domain ids usable with the default port mapping (7400 + 250 * id).
inline constexpr int kMaxDomainId = 232;

class Participant {
 public:
  // `name` shows in discovery (e.g. "world", "agent-3"). The domain id and
  // the transport, discovery and security settings come from `options`.
  Participant(const NodeOptions& options, const std::string& name, spdlog::logger& log);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* get() { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() { return subscriber_; }
  spdlog::logger& log() { return log_; }
  int domain_id() const { return domain_id_; }
  // True when built with NodeOptions::loss_percent > 0: endpoints must not
  // use data-sharing, which would bypass the lossy transport.
  bool lossy() const { return lossy_; }
  // LossTimeoutScale of the loss percentage (1 without loss).
  double loss_scale() const { return loss_scale_; }
  // Hex GUID prefix of this participant (see guid.hpp).
  std::string prefix() const;

  // The topic "uavsim/<short_name>" of type `type`, created on first use.
  eprosima::fastdds::dds::Topic* GetTopic(const std::string& short_name, eprosima::fastdds::dds::TypeSupport type);
  // A content filtered topic on `topic`, filter class `filter_class` (e.g.
  // kInstanceFilterClass; Fast DDS's DDSSQL needs TypeObjects we lack):
  // its readers announce the filter, and Fast DDS writers that can evaluate
  // it do (writer-side filtering: a sample the reader does not want is not
  // sent to it); the reader filters what still comes. Deleted with the
  // participant, after the readers that use it.
  eprosima::fastdds::dds::ContentFilteredTopic* FilteredTopic(eprosima::fastdds::dds::Topic* topic,
                                                              const std::string& expression,
                                                              const std::vector<std::string>& parameters,
                                                              const std::string& filter_class);

 private:
  spdlog::logger& log_;
  int domain_id_;
  bool lossy_ = false;
  double loss_scale_ = 1.0;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::vector<eprosima::fastdds::dds::ContentFilteredTopic*> filtered_topics_;
  // Logs remote participants coming and going (debug) and leases that
  // expired (info: under load, a lapsed lease is the first sign of a peer
  // that will not match).
  class DiscoveryLog;
  std::unique_ptr<DiscoveryLog> discovery_log_;
};

}  // namespace uavsim::dds
