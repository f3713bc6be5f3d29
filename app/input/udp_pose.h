#pragma once
// The network pose stream: one UDP datagram per device sample, on 127.0.0.1 only.
//
// Layout (little-endian, exactly 48 bytes; version 1):
//   offset size type  field
//        0    4 u32   magic 0x4F505353 (the bytes "SSPO")
//        4    2 u16   version, 1
//        6    2 u16   device: 0 left hand, 1 right hand
//        8    4 u32   sequence number (informational)
//       12   12 f32x3 tip position x, y, z [m]
//       24   16 f32x4 tip orientation quaternion w, x, y, z (unit, +-1e-3)
//       40    4 f32   jaw opening angle [rad], 0 closed .. 0.6 open
//       44    4 u32   flags: bit 0 clutch held, bit 1 absolute pose (world frame, no scaling);
//                     other bits must be 0
// Anything else (another size, magic, version, device, non-finite numbers, a quaternion that
// is not unit, unknown flags) is counted and dropped.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/input/console.h"

namespace app {

inline constexpr std::uint32_t kPoseMagic = 0x4F505353;
inline constexpr std::uint16_t kPoseVersion = 1;
inline constexpr std::size_t kPosePacketSize = 48;
inline constexpr std::uint32_t kPoseFlagClutch = 1u << 0;
inline constexpr std::uint32_t kPoseFlagAbsolute = 1u << 1;

struct PosePacket {
  std::uint16_t device = 0;
  std::uint32_t sequence = 0;
  MasterSample sample;
};

enum class PacketError { None, Truncated, Oversized, BadMagic, BadVersion, BadDevice, NonFinite, BadQuaternion, BadFlags };
const char* packetErrorName(PacketError e);

struct PacketDecode {
  std::optional<PosePacket> packet;
  PacketError error = PacketError::None;
};

PacketDecode decodePosePacket(const std::uint8_t* data, std::size_t size);
std::array<std::uint8_t, kPosePacketSize> encodePosePacket(const PosePacket& packet);

struct UdpStats {
  std::int64_t received = 0;   ///< datagrams read
  std::int64_t accepted = 0;
  std::int64_t truncated = 0;  ///< shorter than 48 bytes
  std::int64_t oversized = 0;  ///< longer than 48 bytes
  std::int64_t malformed = 0;  ///< 48 bytes that do not decode
  std::int64_t dropped() const { return truncated + oversized + malformed; }
};

class UdpPoseReceiver {
 public:
  UdpPoseReceiver() = default;
  ~UdpPoseReceiver();
  UdpPoseReceiver(const UdpPoseReceiver&) = delete;
  UdpPoseReceiver& operator=(const UdpPoseReceiver&) = delete;

  // Binds 127.0.0.1:port (0: any free port). Empty on success, else why not.
  std::string open(int port);
  int port() const { return port_; }
  // Reads every waiting datagram without blocking and appends the valid ones, in arrival order.
  void poll(std::vector<PosePacket>& out);
  const UdpStats& stats() const { return stats_; }

 private:
  int socket_ = -1;
  int port_ = 0;
  UdpStats stats_;
};

}  // namespace app
