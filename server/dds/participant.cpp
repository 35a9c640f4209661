#include "dds/participant.hpp"

#include <cstdlib>
#include <memory>

namespace flockxr::dds {
namespace {

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using Qos = std::unique_ptr<dds_qos_t, QosDeleter>;

Qos profile_qos(Profile profile) {
  Qos q(dds_create_qos());
  switch (profile) {
    case Profile::kSensorData:
      dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 5);
      dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
      break;
    case Profile::kDefault:
      // A short blocking time: a writer never holds a CAF worker for long.
      dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(2));
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 10);
      dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
      break;
    case Profile::kPx4Out:
      dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
      dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      break;
  }
  return q;
}

dds_entity_t topic(dds_entity_t participant, const dds_topic_descriptor_t& type, const std::string& name) {
  // Topics are created without QoS: ROS 2 puts the QoS on readers and writers.
  return dds_create_topic(participant, &type, name.c_str(), nullptr, nullptr);
}

}  // namespace

std::string discovery_config(const Discovery& d) {
  if (!d.multicast && d.peers.empty()) return "";
  std::string xml = "<CycloneDDS><Domain Id=\"any\">";
  if (d.multicast) xml += "<General><AllowMulticast>spdp</AllowMulticast></General>";
  if (!d.peers.empty()) {
    xml += "<Discovery><Peers>";
    for (const auto& p : d.peers) xml += "<Peer Address=\"" + p + "\"/>";
    xml += "</Peers></Discovery>";
  }
  return xml + "</Domain></CycloneDDS>";
}

Result<Entity> make_participant(int domain, const Discovery& discovery) {
  if (const std::string extra = discovery_config(discovery); !extra.empty()) {
    // CYCLONEDDS_URI first, ours after it (later entries win). The domain lives until the
    // process ends (deleting the participant does not delete an explicitly created domain).
    const char* uri = std::getenv("CYCLONEDDS_URI");
    const std::string config = (uri && *uri ? std::string(uri) + "," : std::string()) + extra;
    if (domain < 0) domain = 0;
    const dds_entity_t d = dds_create_domain(static_cast<dds_domainid_t>(domain), config.c_str());
    if (d < 0) return io_error("cannot create DDS domain " + std::to_string(domain) + ": " + dds_strretcode(d));
  }
  Qos q(dds_create_qos());
  static constexpr char kUserData[] = "enclave=/;";
  dds_qset_userdata(q.get(), kUserData, sizeof kUserData - 1);
  const dds_entity_t p = dds_create_participant(domain < 0 ? DDS_DOMAIN_DEFAULT : static_cast<dds_domainid_t>(domain), q.get(), nullptr);
  if (p < 0) return io_error(std::string("cannot create a DDS participant: ") + dds_strretcode(p));
  return Entity(p);
}

std::string topic_name(std::string_view drone, std::string_view leaf) {
  std::string s = "rt/";
  s += drone;
  s += '/';
  s += leaf;
  return s;
}

dds_entity_t make_reader(dds_entity_t participant, const dds_topic_descriptor_t& type, const std::string& name,
                         Profile profile) {
  const dds_entity_t t = topic(participant, type, name);
  if (t < 0) return t;
  return dds_create_reader(participant, t, profile_qos(profile).get(), nullptr);
}

dds_entity_t make_writer(dds_entity_t participant, const dds_topic_descriptor_t& type, const std::string& name,
                         Profile profile) {
  const dds_entity_t t = topic(participant, type, name);
  if (t < 0) return t;
  return dds_create_writer(participant, t, profile_qos(profile).get(), nullptr);
}

double wall_now_s() { return static_cast<double>(dds_time()) * 1e-9; }

}  // namespace flockxr::dds
