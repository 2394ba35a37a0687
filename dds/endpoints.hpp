// Typed RAII DataWriter / DataReader on a uavsim topic, created from the
// topic's XML profiles ("uavsim.<topic>.writer/reader"). Each keeps the set of
// matched remote endpoints (by participant GUID prefix) and, for readers, the
// writers' liveliness, and pokes a shared Wakeup on every change or sample so
// the owner's main loop can wait instead of polling.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "dds/dds_error.hpp"
#include "dds/guid.hpp"
#include "dds/participant.hpp"
#include "dds/profiles.hpp"
#include "dds/qos_log.hpp"
#include "dds/safe_type.hpp"
#include "dds/wakeup.hpp"

namespace uavsim::dds {

// Under loss, liveliness assertions are lost too: a lease `scale` times as
// long (and announcements as far apart) keeps a live peer from lapsing.
inline void ScaleLiveliness(eprosima::fastdds::dds::LivelinessQosPolicy& l, double scale) {
  auto scaled = [scale](eprosima::fastrtps::Duration_t& d) {
    if (d == eprosima::fastrtps::c_TimeInfinite) return;
    const double s = (static_cast<double>(d.seconds) + d.nanosec * 1e-9) * scale;
    d = eprosima::fastrtps::Duration_t(s);
  };
  scaled(l.lease_duration);
  scaled(l.announcement_period);
}

// Remote endpoints currently matched, counted per participant prefix.
class MatchSet {
 public:
  void Change(const std::string& prefix, int delta) {
    std::lock_guard<std::mutex> lock(mutex_);
    int& n = by_prefix_[prefix];
    n += delta;
    if (n <= 0) by_prefix_.erase(prefix);
  }
  bool Has(const std::string& prefix) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return by_prefix_.count(prefix) != 0;
  }
  int count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    int total = 0;
    for (const auto& kv : by_prefix_) total += kv.second;
    return total;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, int> by_prefix_;
};

// A reader's content filter: an expression of the filter class with
// parameters %0, %1, ... (dds/instance_filter.hpp: the one class uavsim uses).
struct ContentFilter {
  std::string filter_class;
  std::string expression;
  std::vector<std::string> parameters;
};

template <typename T, typename PubSubType>
class Writer : public eprosima::fastdds::dds::DataWriterListener {
 public:
  // `filtered_readers`: how many matched readers with a content filter this
  // writer evaluates the filter for (writer-side filtering; Fast DDS's
  // default is 32, the readers beyond get every sample and filter it
  // themselves). Writer-side filtering needs a writer of infinite liveliness.
  Writer(Participant& participant, const std::string& topic, Wakeup* wakeup = nullptr, std::size_t filtered_readers = 0)
      : participant_(participant), topic_(topic), wakeup_(wakeup) {
    using namespace eprosima::fastdds::dds;
    Topic* t = participant.GetTopic(topic, TypeSupport(new SafePubSubType<PubSubType>()));
    DataWriterQos qos;
    CheckRc(participant.publisher()->get_datawriter_qos_from_profile(WriterProfile(topic), qos),
            "get_datawriter_qos_from_profile(" + WriterProfile(topic) + ")");
    if (participant.lossy()) {
      qos.data_sharing().off();
      ScaleLiveliness(qos.liveliness(), participant.loss_scale());
    }
    if (filtered_readers > 0) qos.writer_resource_limits().reader_filters_allocation.maximum = filtered_readers;
    writer_ = CheckCreated(participant.publisher()->create_datawriter(t, qos, this, StatusMask::all()),
                           "create_datawriter(" + TopicName(topic) + ")");
    participant.log().debug("writer {}: {}", TopicName(topic), DescribeWriterQos(writer_->get_qos()));
  }
  ~Writer() override {
    writer_->set_listener(nullptr);
    const auto rc = participant_.publisher()->delete_datawriter(writer_);
    if (rc != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      participant_.log().warn("delete_datawriter({}): {}", TopicName(topic_), ReturnCodeName(rc));
    }
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Throws DdsError if the sample could not be written (e.g. history full).
  void Write(const T& sample) {
    // DataWriter::write(void*) reports with a bool in Fast DDS 2.9.
    if (!writer_->write(const_cast<T*>(&sample))) {
      throw DdsError("write(" + TopicName(topic_) + ") failed");
    }
  }

  // Blocks until every matched reliable reader acknowledged every sample
  // written so far, or `timeout_s` passed (negative: 0). True when all were
  // acknowledged. Fast DDS 2.9 reports TRANSIENT_LOCAL writers as never fully
  // acknowledged here (measured), so for those it is best effort.
  bool WaitForAcknowledgments(double timeout_s) {
    const eprosima::fastrtps::Duration_t wait(timeout_s > 0 ? timeout_s : 0.0);
    return writer_->wait_for_acknowledgments(wait) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  const MatchSet& matched() const { return matched_; }

  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    matched_.Change(PrefixOf(s.last_subscription_handle), s.current_count_change);
    participant_.log().trace("{} writer matched {} ({:+d})", TopicName(topic_), PrefixOf(s.last_subscription_handle),
                             s.current_count_change);
    if (wakeup_) wakeup_->Notify();
  }

 private:
  Participant& participant_;
  std::string topic_;
  Wakeup* wakeup_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  MatchSet matched_;
};

template <typename T, typename PubSubType>
class Reader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // With a `filter`, the reader reads a content filtered topic on `topic`
  // (Participant::FilteredTopic): only samples that pass it. With `on_data`,
  // new samples call it on Fast DDS's receive thread (with the reader's own
  // recursive lock held: it may TakeAll, and must never wait for a lock that
  // a thread holds while it takes from, creates or deletes a reader) instead
  // of waking the owner; the owner then takes samples only there.
  Reader(Participant& participant, const std::string& topic, Wakeup* wakeup = nullptr,
         const ContentFilter* filter = nullptr, std::function<void()> on_data = {})
      : participant_(participant), topic_(topic), wakeup_(wakeup), on_data_(std::move(on_data)) {
    using namespace eprosima::fastdds::dds;
    Topic* related = participant.GetTopic(topic, TypeSupport(new SafePubSubType<PubSubType>()));
    TopicDescription* t = related;
    if (filter) t = participant.FilteredTopic(related, filter->expression, filter->parameters, filter->filter_class);
    DataReaderQos qos;
    CheckRc(participant.subscriber()->get_datareader_qos_from_profile(ReaderProfile(topic), qos),
            "get_datareader_qos_from_profile(" + ReaderProfile(topic) + ")");
    if (participant.lossy()) {
      qos.data_sharing().off();
      ScaleLiveliness(qos.liveliness(), participant.loss_scale());
    }
    reader_ = CheckCreated(participant.subscriber()->create_datareader(t, qos, this, StatusMask::all()),
                           "create_datareader(" + TopicName(topic) + ")");
    participant.log().debug("reader {}: {}", TopicName(topic), DescribeReaderQos(reader_->get_qos()));
  }
  ~Reader() override {
    reader_->set_listener(nullptr);
    const auto rc1 = reader_->delete_contained_entities();
    const auto rc2 = participant_.subscriber()->delete_datareader(reader_);
    if (rc1 != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK ||
        rc2 != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      participant_.log().warn("delete_datareader({}): {} {}", TopicName(topic_), ReturnCodeName(rc1),
                              ReturnCodeName(rc2));
    }
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Takes every sample available: on_sample(const T&, const SampleInfo&) for
  // data, on_instance(const SampleInfo&) for instance changes without data
  // (disposed, no writers). Returns the number of data samples.
  template <typename OnSample, typename OnInstance>
  std::size_t TakeAll(OnSample&& on_sample, OnInstance&& on_instance) {
    using eprosima::fastrtps::types::ReturnCode_t;
    std::size_t n = 0;
    for (;;) {
      eprosima::fastdds::dds::SampleInfo info;
      const ReturnCode_t rc = reader_->take_next_sample(&scratch_, &info);
      if (rc == ReturnCode_t::RETCODE_NO_DATA) break;
      CheckRc(rc, "take_next_sample(" + TopicName(topic_) + ")");
      if (info.valid_data) {
        ++n;
        on_sample(static_cast<const T&>(scratch_), info);
      } else {
        on_instance(info);
      }
    }
    return n;
  }
  template <typename OnSample>
  std::size_t TakeAll(OnSample&& on_sample) {
    return TakeAll(std::forward<OnSample>(on_sample), [](const eprosima::fastdds::dds::SampleInfo&) {});
  }

  const MatchSet& matched() const { return matched_; }
  // Writers currently alive by their liveliness QoS (0 once a killed writer's
  // lease expired).
  int alive_writers() const { return alive_.load(); }
  // Times a writer went from alive to not alive.
  int writers_lost() const { return lost_.load(); }
  // Participants (prefixes) with a writer whose liveliness lapsed.
  const MatchSet& not_alive() const { return not_alive_; }

  // Wake the owner only once `n` samples are unread (n = 1: every sample;
  // kNeverWake: only matches and liveliness). Waking a process's main thread
  // per sample costs a context switch each; a lockstep step needs all of
  // them anyway. Call after TakeAll, then check unread() before waiting.
  static constexpr std::uint64_t kNeverWake = ~0ULL;
  void WakeWhenUnread(std::uint64_t n) { wake_threshold_.store(n); }
  std::uint64_t unread() const { return reader_->get_unread_count(); }

  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    if (on_data_) {
      on_data_();
      return;
    }
    const std::uint64_t t = wake_threshold_.load();
    if (wakeup_ && (t <= 1 || (t != kNeverWake && r->get_unread_count() >= t))) wakeup_->Notify();
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    matched_.Change(PrefixOf(s.last_publication_handle), s.current_count_change);
    participant_.log().trace("{} reader matched {} ({:+d})", TopicName(topic_), PrefixOf(s.last_publication_handle),
                             s.current_count_change);
    if (wakeup_) wakeup_->Notify();
  }
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
    alive_.store(s.alive_count);
    if (s.not_alive_count_change > 0) lost_.fetch_add(s.not_alive_count_change);
    const std::string prefix = PrefixOf(s.last_publication_handle);
    participant_.log().trace("{} liveliness of {}: alive {} ({:+d}) not alive {} ({:+d})", TopicName(topic_), prefix,
                             s.alive_count, s.alive_count_change, s.not_alive_count, s.not_alive_count_change);
    if (s.alive_count_change > 0) not_alive_.Change(prefix, -1000);  // alive again: forget
    if (s.not_alive_count_change > 0) not_alive_.Change(prefix, s.not_alive_count_change);
    if (wakeup_) wakeup_->Notify();
  }

 private:
  Participant& participant_;
  std::string topic_;
  Wakeup* wakeup_;
  std::function<void()> on_data_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  T scratch_;
  MatchSet matched_;
  MatchSet not_alive_;
  std::atomic<int> alive_{0};
  std::atomic<std::uint64_t> wake_threshold_{1};
  std::atomic<int> lost_{0};
};

}  // namespace uavsim::dds
