// Domain registry design: a process-wide map domain id -> weak_ptr<Domain>
// under one mutex. A configured Participant holds a shared_ptr; the last one
// out deletes the Cyclone domain (which Cyclone does not do by itself for a
// dds_create_domain handle). Shared pointers obtained under the mutex are
// always released after unlocking, because ~Domain takes the mutex too.
#include "shared/msg/dds/participant.hpp"

#include <charconv>
#include <cstdlib>
#include <map>
#include <mutex>
#include <vector>

#include "shared/msg/dds/error.hpp"
#include "shared/msg/dds/qos.hpp"

namespace pecman::dds {

struct Participant::Domain {
  dds_entity_t handle = 0;
  std::uint32_t id = 0;
  std::string config;
  ~Domain();
};

namespace {

std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}
std::map<std::uint32_t, std::weak_ptr<Participant::Domain>>& registry() {
  static std::map<std::uint32_t, std::weak_ptr<Participant::Domain>> r;
  return r;
}

Result<std::shared_ptr<Participant::Domain>> acquireDomain(std::uint32_t id, const std::string& config) {
  std::shared_ptr<Participant::Domain> live;  // released after the lock (see top)
  std::lock_guard<std::mutex> lock(registryMutex());
  auto it = registry().find(id);
  if (it != registry().end()) live = it->second.lock();
  if (live) {
    if (!config.empty() && live->config != config) {
      return core::makeError("domain " + std::to_string(id) +
                             " already exists in this process with a different Cyclone config");
    }
    return live;
  }
  if (config.empty()) return std::shared_ptr<Participant::Domain>();  // implicit domain (CYCLONEDDS_URI)
  const dds_entity_t d = dds_create_domain(id, config.c_str());
  if (d == DDS_RETCODE_PRECONDITION_NOT_MET) {
    return core::makeError("domain " + std::to_string(id) +
                           " already exists in this process without our config (a participant created "
                           "without ParticipantOptions::config); create configured participants first");
  }
  if (d < 0) return ddsError("dds_create_domain(domain " + std::to_string(id) + ", config)", d);
  live = std::make_shared<Participant::Domain>();
  live->handle = d;
  live->id = id;
  live->config = config;
  registry()[id] = live;
  return live;
}

}  // namespace

Participant::Domain::~Domain() {
  std::lock_guard<std::mutex> lock(registryMutex());
  dds_delete(handle);
  auto it = registry().find(id);
  if (it != registry().end() && it->second.expired()) registry().erase(it);
}

Result<std::uint32_t> parseDomainId(std::string_view text, std::string_view source) {
  std::uint32_t v = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end || v > kMaxDomainId) {
    return core::makeError(std::string(source) + ": domain id '" + std::string(text) + "' is not an integer in 0.." +
                           std::to_string(kMaxDomainId));
  }
  return v;
}

Result<std::uint32_t> resolveDomainId(const ParticipantOptions& options) {
  if (options.domain_id) {
    if (*options.domain_id > kMaxDomainId) {
      return core::makeError("ParticipantOptions.domain_id " + std::to_string(*options.domain_id) +
                             " is above " + std::to_string(kMaxDomainId));
    }
    return *options.domain_id;
  }
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (env == nullptr || *env == '\0') return 0u;
  return parseDomainId(env, "ROS_DOMAIN_ID");
}

Result<Participant> Participant::create(const ParticipantOptions& options) {
  auto id = resolveDomainId(options);
  if (!id) return id.error();
  std::vector<Property> props;
  if (options.security) {
    auto p = securityProperties(*options.security);
    if (!p) return p.error();
    props = std::move(*p);
  }
  auto domain = acquireDomain(*id, options.config);
  if (!domain) return domain.error();
  QosPtr qos(dds_create_qos());
  const std::string user_data = "enclave=" + options.enclave + ";";
  dds_qset_userdata(qos.get(), user_data.data(), user_data.size());
  for (const auto& [name, value] : props) dds_qset_prop(qos.get(), name.c_str(), value.c_str());
  const dds_entity_t pp = dds_create_participant(*id, qos.get(), nullptr);
  if (pp < 0) {
    return ddsError("dds_create_participant(domain " + std::to_string(*id) +
                        (options.security ? ", with DDS Security)" : ")"),
                    pp);
  }
  return Participant(std::move(*domain), pp, *id);
}

Participant::Participant(Participant&& o) noexcept
    : domain_(std::move(o.domain_)), participant_(o.participant_), domain_id_(o.domain_id_) {
  o.participant_ = 0;
}

Participant& Participant::operator=(Participant&& o) noexcept {
  if (this != &o) {
    release();
    domain_ = std::move(o.domain_);
    participant_ = o.participant_;
    domain_id_ = o.domain_id_;
    o.participant_ = 0;
  }
  return *this;
}

Participant::~Participant() { release(); }

void Participant::release() noexcept {
  if (participant_ > 0) dds_delete(participant_);
  participant_ = 0;
  domain_.reset();
}

Result<std::array<std::uint8_t, 16>> Participant::guid() const {
  dds_guid_t g;
  const dds_return_t rc = dds_get_guid(participant_, &g);
  if (rc < 0) return ddsError("dds_get_guid(participant)", rc);
  std::array<std::uint8_t, 16> out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = g.v[i];
  return out;
}

}  // namespace pecman::dds
