#include "dds/participant.hpp"

#include <cstdint>
#include <random>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "dds/dds_error.hpp"
#include "dds/discovery.hpp"
#include "dds/guid.hpp"
#include "dds/instance_filter.hpp"
#include "dds/lossy_transport.hpp"
#include "dds/profiles.hpp"
#include "dds/qos_log.hpp"
#include "dds/security.hpp"

namespace uavsim::dds {

using namespace eprosima::fastdds::dds;

class Participant::DiscoveryLog : public DomainParticipantListener {
 public:
  explicit DiscoveryLog(spdlog::logger& log) : log_(log) {}
  void on_participant_discovery(DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    const std::string who =
        PrefixText(info.info.m_guid.guidPrefix) + " ('" + info.info.m_participantName.to_string() + "')";
    switch (info.status) {
      case Info::DISCOVERED_PARTICIPANT: log_.debug("participant discovered: {}", who); break;
      case Info::CHANGED_QOS_PARTICIPANT: log_.trace("participant changed: {}", who); break;
      case Info::REMOVED_PARTICIPANT: log_.debug("participant left: {}", who); break;
      case Info::DROPPED_PARTICIPANT: log_.info("participant dropped (its lease expired): {}", who); break;
    }
  }

 private:
  spdlog::logger& log_;
};

Participant::Participant(const NodeOptions& options, const std::string& name, spdlog::logger& log)
    : log_(log), domain_id_(options.domain_id) {
  const int domain_id = options.domain_id;
  if (domain_id < 0 || domain_id > kMaxDomainId) {
    throw DdsError("domain id must be in 0.." + std::to_string(kMaxDomainId) + ", got " + std::to_string(domain_id));
  }
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipantQos qos;
  const char* profile = ParticipantProfileFor(options);
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw ProfileError(std::string("participant profile '") + profile +
                       "' not loaded (missing from the profiles file, or invalid: see the Fast DDS log)");
  }
  const std::string discovery = ApplyDiscovery(options, domain_id, qos);
  if (!discovery.empty()) log_.info("discovery: {}", discovery);
  qos.name(name);
  if (options.loss_percent > 0) {
    // Each participant draws its own loss pattern: only timing depends on
    // it, never a run's result.
    std::random_device entropy;
    const std::uint64_t seed = (static_cast<std::uint64_t>(entropy()) << 32) ^ entropy();
    UseLossyTransport(qos, options.loss_percent, seed);
    lossy_ = true;
    loss_scale_ = LossTimeoutScale(options.loss_percent);
    log_.info(
        "lossy test transport: {} % of sent datagrams dropped at random (seed {:#x}), shared memory and "
        "data-sharing off",
        options.loss_percent, seed);
  }
  const SecurityFiles security = ApplySecurity(options, name, qos);
  discovery_log_ = std::make_unique<DiscoveryLog>(log_);
  participant_ = CheckCreated(
      factory->create_participant(domain_id, qos, discovery_log_.get(), StatusMask::none()),
      "create_participant(domain " + std::to_string(domain_id) +
          (security.identity.empty() ? std::string()
                                     : ", DDS-Security identity '" + security.identity + "' of " + options.secure_dir) +
          ")");
  if (!security.identity.empty()) {
    log_.info("DDS-Security on: identity '{}' ({}), governance {}", security.identity, security.identity_certificate,
              security.governance);
  }
  try {
    publisher_ = CheckCreated(participant_->create_publisher(PUBLISHER_QOS_DEFAULT), "create_publisher");
    subscriber_ = CheckCreated(participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT), "create_subscriber");
    // Before any endpoint: a writer evaluates the filters of the readers it
    // matches with the factories registered then.
    CheckRc(participant_->register_content_filter_factory(kInstanceFilterClass, &InstanceFilterFactory::Get()),
            std::string("register_content_filter_factory(") + kInstanceFilterClass + ")");
  } catch (...) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw;
  }
  log_.debug("participant '{}' domain {} prefix {}: {}", name, domain_id, prefix(),
             DescribeParticipantQos(participant_->get_qos()));
}

Participant::~Participant() {
  // Endpoints (Writer/Reader) are deleted by their owners before this runs;
  // delete_contained_entities catches anything left.
  for (ContentFilteredTopic* t : filtered_topics_) {
    if (const auto rc = participant_->delete_contentfilteredtopic(t); rc != ReturnCode_t::RETCODE_OK) {
      log_.warn("participant teardown: delete_contentfilteredtopic {}", ReturnCodeName(rc));
    }
  }
  const auto rc1 = participant_->delete_contained_entities();
  const auto rc2 = DomainParticipantFactory::get_instance()->delete_participant(participant_);
  if (rc1 != ReturnCode_t::RETCODE_OK || rc2 != ReturnCode_t::RETCODE_OK) {
    log_.warn("participant teardown: delete_contained_entities {}, delete_participant {}", ReturnCodeName(rc1),
              ReturnCodeName(rc2));
  }
}

std::string Participant::prefix() const { return PrefixText(participant_->guid().guidPrefix); }

Topic* Participant::GetTopic(const std::string& short_name, TypeSupport type) {
  auto it = topics_.find(short_name);
  if (it != topics_.end()) return it->second;
  CheckRc(type.register_type(participant_), "register_type(" + type.get_type_name() + ")");
  Topic* topic =
      CheckCreated(participant_->create_topic(TopicName(short_name), type.get_type_name(), TOPIC_QOS_DEFAULT),
                   "create_topic(" + TopicName(short_name) + ")");
  topics_.emplace(short_name, topic);
  return topic;
}

ContentFilteredTopic* Participant::FilteredTopic(Topic* topic, const std::string& expression,
                                                 const std::vector<std::string>& parameters,
                                                 const std::string& filter_class) {
  const std::string name = topic->get_name() + "/filtered/" + std::to_string(filtered_topics_.size());
  ContentFilteredTopic* t =
      CheckCreated(participant_->create_contentfilteredtopic(name, topic, expression, parameters, filter_class.c_str()),
                   "create_contentfilteredtopic(" + name + ", \"" + expression + "\")");
  filtered_topics_.push_back(t);
  return t;
}

}  // namespace uavsim::dds
