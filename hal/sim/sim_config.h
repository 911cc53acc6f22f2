#pragma once
// Backend `sim`'s device settings: none. A simulated device is the cell's model (models/, the
// scenario's world: and physics: sections), so `devices.<device>.sim` is no section.
namespace testbed::hal::sim {

struct SimConfig {
  static constexpr const char* kName = "sim";
  template <class V>
  void visit(V&) {}
};

}  // namespace testbed::hal::sim
