// SocketCAN around the socket (io_adapters/can/socketcan.h): our frames against the
// kernel's struct can_frame / canfd_frame layout (<linux/can.h>: id with EFF/RTR flags,
// len, FD flags, data at byte 8), and opening an interface that is not there fails with
// its name (this machine has no CAN interface and no vcan module).

#include "io_adapters/can/socketcan.h"

#include <gtest/gtest.h>

#include "io_adapters/can/can_port.h"
#include "io_adapters/link/byte_link.h"

namespace evtol::can {
namespace {

TEST(SocketCan, ClassicFramesHaveTheKernelLayout) {
  CanFrame f;
  f.id = 0x123;
  f.len = 3;
  f.data[0] = 0x11, f.data[1] = 0x22, f.data[2] = 0x33;
  const std::vector<std::uint8_t> k = to_socketcan(f);
  ASSERT_EQ(k.size(), 16u);  // CAN_MTU
  EXPECT_EQ(std::vector<std::uint8_t>(k.begin(), k.begin() + 12),
            (std::vector<std::uint8_t>{0x23, 0x01, 0, 0, 3, 0, 0, 0, 0x11, 0x22, 0x33, 0}));
  f.extended = true;
  f.id = 0x12ABCDEF;
  const std::vector<std::uint8_t> e = to_socketcan(f);
  EXPECT_EQ(std::vector<std::uint8_t>(e.begin(), e.begin() + 4), (std::vector<std::uint8_t>{0xEF, 0xCD, 0xAB, 0x92}))
      << "CAN_EFF_FLAG is bit 31";
  CanFrame back;
  ASSERT_TRUE(from_socketcan(e, back));
  EXPECT_EQ(back, f);
  CanFrame r;
  r.id = 0x7FF;
  r.remote = true;
  ASSERT_TRUE(from_socketcan(to_socketcan(r), back));
  EXPECT_TRUE(back.remote);
  EXPECT_EQ(to_socketcan(r)[3], 0x40) << "CAN_RTR_FLAG is bit 30";
}

TEST(SocketCan, FdFramesAndWhatIsNotAFrame) {
  CanFrame f;
  f.fd = true;
  f.bitrate_switch = true;
  f.id = 0x10;
  f.len = 64;
  for (int i = 0; i < 64; ++i) f.data[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
  const std::vector<std::uint8_t> k = to_socketcan(f);
  ASSERT_EQ(k.size(), 72u);  // CANFD_MTU
  EXPECT_EQ(k[4], 64);
  EXPECT_EQ(k[5], 0x01) << "CANFD_BRS";
  EXPECT_EQ(k[8 + 63], 63);
  CanFrame back;
  ASSERT_TRUE(from_socketcan(k, back));
  EXPECT_EQ(back, f);
  std::vector<std::uint8_t> err = to_socketcan(CanFrame{});
  err[3] = 0x20;  // CAN_ERR_FLAG
  EXPECT_FALSE(from_socketcan(err, back));
  EXPECT_FALSE(from_socketcan(std::vector<std::uint8_t>(20, 0), back));
  f.len = 10;
  EXPECT_THROW(to_socketcan(f), std::invalid_argument);
}

TEST(SocketCan, AnInterfaceThatIsNotThereIsNamed) {
  try {
    SocketCanPort p("evtolcan9");
    ADD_FAILURE() << "opened a CAN interface that does not exist";
  } catch (const io::LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("evtolcan9"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SocketCanPort(std::string(40, 'x')), io::LinkError);
  EXPECT_THROW(open_can_port("can0", "", 500000, 100), std::invalid_argument);
  EXPECT_THROW(open_can_port("pty:/tmp/x", "master", 500000, 100), std::invalid_argument);
}

}  // namespace
}  // namespace evtol::can
