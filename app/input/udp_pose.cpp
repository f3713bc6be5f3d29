#include "app/input/udp_pose.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace app {
namespace {

static_assert(std::endian::native == std::endian::little, "the pose layout is read in place as little-endian");

template <class T>
T load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class T>
void store(std::uint8_t* p, T v) {
  std::memcpy(p, &v, sizeof v);
}

}  // namespace

const char* packetErrorName(PacketError e) {
  switch (e) {
    case PacketError::None: return "none";
    case PacketError::Truncated: return "truncated";
    case PacketError::Oversized: return "oversized";
    case PacketError::BadMagic: return "bad magic";
    case PacketError::BadVersion: return "bad version";
    case PacketError::BadDevice: return "bad device";
    case PacketError::NonFinite: return "non-finite value";
    case PacketError::BadQuaternion: return "quaternion not unit";
    case PacketError::BadFlags: return "unknown flags";
  }
  return "?";
}

PacketDecode decodePosePacket(const std::uint8_t* data, std::size_t size) {
  if (size < kPosePacketSize) return {std::nullopt, PacketError::Truncated};
  if (size > kPosePacketSize) return {std::nullopt, PacketError::Oversized};
  if (load<std::uint32_t>(data) != kPoseMagic) return {std::nullopt, PacketError::BadMagic};
  if (load<std::uint16_t>(data + 4) != kPoseVersion) return {std::nullopt, PacketError::BadVersion};
  PosePacket p;
  p.device = load<std::uint16_t>(data + 6);
  if (p.device > 1) return {std::nullopt, PacketError::BadDevice};
  p.sequence = load<std::uint32_t>(data + 8);
  float f[8];
  for (int i = 0; i < 8; ++i) {
    f[i] = load<float>(data + 12 + 4 * i);
    if (!std::isfinite(f[i])) return {std::nullopt, PacketError::NonFinite};
  }
  const std::uint32_t flags = load<std::uint32_t>(data + 44);
  if (flags & ~(kPoseFlagClutch | kPoseFlagAbsolute)) return {std::nullopt, PacketError::BadFlags};
  const engine::Quat q(f[3], f[4], f[5], f[6]);
  if (std::abs(q.norm() - 1) > 1e-3) return {std::nullopt, PacketError::BadQuaternion};
  p.sample.position = engine::Vec3(f[0], f[1], f[2]);
  p.sample.orientation = q.normalized();
  p.sample.jaw = f[7];
  p.sample.clutch = (flags & kPoseFlagClutch) != 0;
  p.sample.absolute = (flags & kPoseFlagAbsolute) != 0;
  return {p, PacketError::None};
}

std::array<std::uint8_t, kPosePacketSize> encodePosePacket(const PosePacket& p) {
  std::array<std::uint8_t, kPosePacketSize> b{};
  store<std::uint32_t>(b.data(), kPoseMagic);
  store<std::uint16_t>(b.data() + 4, kPoseVersion);
  store<std::uint16_t>(b.data() + 6, p.device);
  store<std::uint32_t>(b.data() + 8, p.sequence);
  const engine::Quat& q = p.sample.orientation;
  const double f[8] = {p.sample.position.x(), p.sample.position.y(), p.sample.position.z(), q.w(), q.x(), q.y(), q.z(),
                       p.sample.jaw};
  for (int i = 0; i < 8; ++i) store<float>(b.data() + 12 + 4 * i, static_cast<float>(f[i]));
  store<std::uint32_t>(b.data() + 44, (p.sample.clutch ? kPoseFlagClutch : 0u) | (p.sample.absolute ? kPoseFlagAbsolute : 0u));
  return b;
}

UdpPoseReceiver::~UdpPoseReceiver() {
  if (socket_ >= 0) close(socket_);
}

std::string UdpPoseReceiver::open(int port) {
  if (socket_ >= 0) return "the pose receiver is already open";
  const int s = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (s < 0) return std::string("cannot create a UDP socket: ") + std::strerror(errno);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (bind(s, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const int e = errno;
    close(s);
    return "cannot listen on UDP 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(e);
  }
  socklen_t len = sizeof addr;
  getsockname(s, reinterpret_cast<sockaddr*>(&addr), &len);
  socket_ = s;
  port_ = ntohs(addr.sin_port);
  return {};
}

void UdpPoseReceiver::poll(std::vector<PosePacket>& out) {
  if (socket_ < 0) return;
  std::uint8_t buffer[kPosePacketSize + 1];
  // Bounded per poll so that a flood cannot stall the frame.
  for (int i = 0; i < 4096; ++i) {
    // MSG_TRUNC: the datagram's real length even when it is longer than the buffer.
    const ssize_t n = recv(socket_, buffer, sizeof buffer, MSG_TRUNC);
    if (n < 0) break;
    ++stats_.received;
    // Only exactly kPosePacketSize bytes are read, so the buffer holds all that is decoded.
    const PacketDecode d = decodePosePacket(buffer, static_cast<std::size_t>(n));
    if (d.packet) {
      ++stats_.accepted;
      out.push_back(*d.packet);
    } else if (d.error == PacketError::Truncated) {
      ++stats_.truncated;
    } else if (d.error == PacketError::Oversized) {
      ++stats_.oversized;
    } else {
      ++stats_.malformed;
    }
  }
}

}  // namespace app
