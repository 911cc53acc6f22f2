// The robot peers' drop and delay faults, with both peers' fault events: what each packet is
// told (sent or dropped, how late), without a peer or a socket.
#include "virtual/packet_faults.h"

#include <gtest/gtest.h>

#include "virtual/abb/fault_plan.h"
#include "virtual/ur/fault_plan.h"

namespace testbed::virtual_peer {
namespace {

TEST(PacketFaults, DropsTheNextNPacketsAndTheDropsAddUp) {
  PacketFaults faults;
  faults.apply(ur::parse_fault("drop@1:2", true));
  faults.apply(ur::parse_fault("drop@1:1", true));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(faults.take_drop()) << "packet " << i;
  EXPECT_FALSE(faults.take_drop());
  EXPECT_FALSE(faults.take_drop());
}

TEST(PacketFaults, DelaysOnlyTheNextPacketAndTheLastDelayCounts) {
  PacketFaults faults;
  EXPECT_EQ(faults.take_delay_s(), 0.0);
  faults.apply(abb::parse_fault("delay@2:0.5"));
  faults.apply(abb::parse_fault("delay@2:0.25"));
  EXPECT_EQ(faults.take_delay_s(), 0.25);
  EXPECT_EQ(faults.take_delay_s(), 0.0);
  EXPECT_FALSE(faults.take_drop());  // a delay drops nothing
}

TEST(PacketFaults, OtherKindsAreNotItsBusiness) {
  PacketFaults faults;
  faults.apply(ur::parse_fault("disconnect@1", true));
  faults.apply(abb::parse_fault("garbage@1"));
  EXPECT_FALSE(faults.take_drop());
  EXPECT_EQ(faults.take_delay_s(), 0.0);
}

}  // namespace
}  // namespace testbed::virtual_peer
