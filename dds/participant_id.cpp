#include "dds/participant_id.hpp"

#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

namespace uavsim::dds {

int PickParticipantId(const PortRule& rule, int domain, int max_id,
                      const std::function<bool(std::uint32_t port)>& port_free) {
  for (int id = 0; id <= max_id; ++id) {
    if (port_free(rule.MetatrafficUnicast(domain, id)) && port_free(rule.UserUnicast(domain, id))) return id;
  }
  return -1;
}

bool PortFreeOnThisHost(std::uint32_t port) {
  if (port > 65535) return false;
  struct stat st {};
  const std::string shm = "/dev/shm/fastrtps_port" + std::to_string(port);
  if (::stat(shm.c_str(), &st) == 0) return false;  // a live or dead participant's shared-memory port
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return true;  // cannot tell: leave it to Fast DDS
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool bound = ::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
  ::close(fd);
  return bound;
}

}  // namespace uavsim::dds
