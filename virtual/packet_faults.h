#pragma once
// The drop:N and delay:S faults of the robot peers, on the packets each streams to its client
// (the virtual UR's RTDE data packages, the virtual IRC5's EgmRobot messages): drop:N adds N
// packets that are not sent, delay:S holds the next packet back S seconds. Not thread-safe: the
// controller's state mutex guards it, as it guards the rest of the fault state.
namespace testbed::virtual_peer {

class PacketFaults {
 public:
  // A drop or a delay fault; any other kind is not this class's. Event is a peer's FaultEvent
  // (virtual/ur/fault_plan.h, virtual/abb/fault_plan.h): both kinds' enums have drop and delay.
  template <class Event>
  void apply(const Event& fault) {
    using Kind = decltype(fault.kind);
    if (fault.kind == Kind::drop) drop_remaining_ += static_cast<long>(fault.argument);
    if (fault.kind == Kind::delay) delay_next_s_ = fault.argument;
  }

  // Whether the packet about to be sent is dropped; asked once a packet.
  bool take_drop() {
    if (drop_remaining_ <= 0) return false;
    --drop_remaining_;
    return true;
  }

  // How late the packet about to be sent leaves (s; 0: on time). The delay is used up.
  double take_delay_s() {
    const double d = delay_next_s_;
    delay_next_s_ = 0.0;
    return d;
  }

 private:
  long drop_remaining_ = 0;
  double delay_next_s_ = 0.0;
};

}  // namespace testbed::virtual_peer
