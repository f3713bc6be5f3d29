// The UDP pose stream on loopback (127.0.0.1 only): packets move the targets as sent; garbage,
// truncated and oversized datagrams are counted and dropped.

#include "app/input/udp_pose.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

namespace app {
namespace {

class Sender {
 public:
  explicit Sender(int port) : socket_(socket(AF_INET, SOCK_DGRAM, 0)) {
    addr_.sin_family = AF_INET;
    addr_.sin_port = htons(static_cast<std::uint16_t>(port));
    addr_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  ~Sender() { close(socket_); }
  void send(const void* data, std::size_t size) {
    ASSERT_EQ(sendto(socket_, data, size, 0, reinterpret_cast<const sockaddr*>(&addr_), sizeof addr_),
              static_cast<ssize_t>(size));
  }

 private:
  int socket_;
  sockaddr_in addr_{};
};

// Polls until `count` datagrams were read (loopback delivery is quick but not instantaneous).
std::vector<PosePacket> receive(UdpPoseReceiver& r, std::int64_t count) {
  std::vector<PosePacket> out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (r.stats().received < count && std::chrono::steady_clock::now() < deadline) {
    r.poll(out);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return out;
}

PosePacket pose(std::uint16_t device, const engine::Vec3& p, double jaw, bool absolute, bool clutch = false) {
  PosePacket packet;
  packet.device = device;
  packet.sequence = 7;
  packet.sample.position = p;
  packet.sample.orientation = engine::Quat(Eigen::AngleAxisd(0.3, engine::Vec3::UnitZ()));
  packet.sample.jaw = jaw;
  packet.sample.absolute = absolute;
  packet.sample.clutch = clutch;
  return packet;
}

TEST(udp_layout, RoundTripAndFixedOffsets) {
  const PosePacket p = pose(1, engine::Vec3(0.01, -0.02, 0.03), 0.25, true, true);
  const auto bytes = encodePosePacket(p);
  EXPECT_EQ(bytes[0], 'S');
  EXPECT_EQ(bytes[1], 'S');
  EXPECT_EQ(bytes[2], 'P');
  EXPECT_EQ(bytes[3], 'O');
  EXPECT_EQ(bytes[4], 1);   // version, little-endian
  EXPECT_EQ(bytes[6], 1);   // device
  EXPECT_EQ(bytes[8], 7);   // sequence
  EXPECT_EQ(bytes[44], 3);  // clutch | absolute
  const PacketDecode d = decodePosePacket(bytes.data(), bytes.size());
  ASSERT_TRUE(d.packet);
  EXPECT_EQ(d.packet->device, 1);
  EXPECT_NEAR((d.packet->sample.position - p.sample.position).norm(), 0, 1e-8);
  EXPECT_NEAR(d.packet->sample.orientation.angularDistance(p.sample.orientation), 0, 1e-6);
  EXPECT_NEAR(d.packet->sample.jaw, 0.25, 1e-7);
  EXPECT_TRUE(d.packet->sample.clutch);
  EXPECT_TRUE(d.packet->sample.absolute);
}

TEST(udp_layout, RejectsWhatIsNotAPosePacket) {
  auto good = encodePosePacket(pose(0, engine::Vec3::Zero(), 0.1, true));
  auto with = [&](std::size_t offset, std::uint8_t value) {
    auto b = good;
    b[offset] = value;
    return decodePosePacket(b.data(), b.size()).error;
  };
  EXPECT_EQ(decodePosePacket(good.data(), 47).error, PacketError::Truncated);
  EXPECT_EQ(decodePosePacket(good.data(), 0).error, PacketError::Truncated);
  EXPECT_EQ(with(0, 'X'), PacketError::BadMagic);
  EXPECT_EQ(with(4, 2), PacketError::BadVersion);
  EXPECT_EQ(with(6, 2), PacketError::BadDevice);
  EXPECT_EQ(with(44, 4), PacketError::BadFlags);
  auto nan = good;
  const float n = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + 16, &n, 4);
  EXPECT_EQ(decodePosePacket(nan.data(), nan.size()).error, PacketError::NonFinite);
  auto q = good;
  const float two = 2;
  std::memcpy(q.data() + 24, &two, 4);
  EXPECT_EQ(decodePosePacket(q.data(), q.size()).error, PacketError::BadQuaternion);
}

TEST(udp_stream, LoopbackPacketsMoveTheTargetsAsSent) {
  UdpPoseReceiver receiver;
  ASSERT_EQ(receiver.open(0), "");
  ASSERT_GT(receiver.port(), 0);
  Sender sender(receiver.port());
  TargetPair targets;
  std::array<ConsoleHand, 2> consoles;

  // Absolute poses: the targets are where the packets say.
  const engine::Vec3 left(0.01, 0.02, -0.03), right(-0.04, 0.005, 0.01);
  for (const PosePacket& p : {pose(0, left, 0.05, true), pose(1, right, 0.5, true)}) {
    const auto b = encodePosePacket(p);
    sender.send(b.data(), b.size());
  }
  std::vector<PosePacket> packets = receive(receiver, 2);
  ASSERT_EQ(packets.size(), 2u);
  for (const PosePacket& p : packets) consoles[p.device].apply(p.sample, 0.5, targets[p.device]);
  EXPECT_NEAR((targets[0].position - left).norm(), 0, 1e-7);
  EXPECT_NEAR((targets[1].position - right).norm(), 0, 1e-7);
  EXPECT_TRUE(targets[0].grasping());
  EXPECT_FALSE(targets[1].grasping());
  EXPECT_NEAR(targets[0].orientation.angularDistance(packets[0].sample.orientation), 0, 1e-6);

  // Relative (console) poses: the first anchors, the next moves by half the master's motion.
  for (const PosePacket& p : {pose(1, engine::Vec3(0.1, 0, 0), 0.5, false), pose(1, engine::Vec3(0.12, 0, 0.02), 0.5, false)}) {
    const auto b = encodePosePacket(p);
    sender.send(b.data(), b.size());
  }
  packets = receive(receiver, 4);
  ASSERT_EQ(packets.size(), 2u);
  for (const PosePacket& p : packets) consoles[p.device].apply(p.sample, 0.5, targets[p.device]);
  EXPECT_NEAR((targets[1].position - (right + engine::Vec3(0.01, 0, 0.01))).norm(), 0, 1e-7);
  EXPECT_EQ(receiver.stats().accepted, 4);
  EXPECT_EQ(receiver.stats().dropped(), 0);
}

TEST(udp_stream, GarbageTruncatedAndOversizedAreCountedAndDropped) {
  UdpPoseReceiver receiver;
  ASSERT_EQ(receiver.open(0), "");
  Sender sender(receiver.port());
  std::uint8_t garbage[kPosePacketSize];
  for (std::size_t i = 0; i < sizeof garbage; ++i) garbage[i] = static_cast<std::uint8_t>(37 * i + 11);
  const auto good = encodePosePacket(pose(0, engine::Vec3(0.001, 0.002, 0.003), 0.3, true));
  std::uint8_t big[1500] = {};
  std::memcpy(big, good.data(), good.size());  // a valid packet with trailing bytes is still too long
  sender.send(garbage, sizeof garbage);
  sender.send(good.data(), 20);
  sender.send(big, sizeof big);
  sender.send(big, kPosePacketSize + 1);
  sender.send(good.data(), 1);
  sender.send(good.data(), good.size());
  const std::vector<PosePacket> packets = receive(receiver, 6);
  const UdpStats& s = receiver.stats();
  EXPECT_EQ(s.received, 6);
  EXPECT_EQ(s.malformed, 1);
  EXPECT_EQ(s.truncated, 2);
  EXPECT_EQ(s.oversized, 2);
  EXPECT_EQ(s.accepted, 1);
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_NEAR((packets[0].sample.position - engine::Vec3(0.001, 0.002, 0.003)).norm(), 0, 1e-8);
}

TEST(udp_stream, ListensOnLoopbackOnly) {
  UdpPoseReceiver receiver;
  ASSERT_EQ(receiver.open(0), "");
  UdpPoseReceiver second;
  EXPECT_NE(second.open(receiver.port()).find("cannot listen on UDP 127.0.0.1:"), std::string::npos);
}

}  // namespace
}  // namespace app
