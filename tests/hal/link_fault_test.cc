// A robot link's fault as its devices report it: the first fault wins, each device names itself
// and the backend, and a fault set from another thread is seen whole.
#include "hal/link_fault.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

namespace testbed::hal {
namespace {

TEST(LinkFault, NoFaultIsOk) {
  const LinkFault f;
  EXPECT_TRUE(f.empty());
  EXPECT_TRUE(f.device_error("arm", "ur").is_ok());
}

TEST(LinkFault, TheFirstFaultWinsAndEachDeviceReportsItAsItsOwn) {
  LinkFault f;
  f.set("connection to the robot lost: closed");
  f.set("the robot left RUNNING");  // a consequence of the first
  EXPECT_EQ(f.message(), "connection to the robot lost: closed");
  const Result arm = f.device_error("arm", "ur");
  EXPECT_EQ(arm.kind, ErrorKind::fault);
  EXPECT_EQ(arm.message, "arm (ur): connection to the robot lost: closed");
  EXPECT_EQ(f.device_error("wrist", "abb").message,
            "wrist (abb): connection to the robot lost: closed");
}

TEST(LinkFault, AFaultFromManyThreadsIsOneOfThemWhole) {
  LinkFault f;
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&f, i] { f.set(std::string(1000, static_cast<char>('a' + i))); });
  }
  for (std::thread& t : threads) t.join();
  const std::string m = f.message();
  ASSERT_EQ(m.size(), 1000u);
  EXPECT_EQ(m, std::string(1000, m.front()));
}

TEST(LinkFault, ALinkErrorIsAConnectionError) {
  const Result r = link_error("arm", "abb", "the EgmSensor target could not be sent");
  EXPECT_EQ(r.kind, ErrorKind::connection);
  EXPECT_EQ(r.message, "arm (abb): the EgmSensor target could not be sent");
}

}  // namespace
}  // namespace testbed::hal
