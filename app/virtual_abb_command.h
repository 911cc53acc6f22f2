#pragma once
// `testbed virtual abb`: the MuJoCo IRB120 cell served as an IRC5 running the project's RAPID
// module, on Robot Web Services 1.0 (HTTP, digest auth) and EGM (UDP: EgmRobot to the PC's
// address and port every sample period) (virtual/abb/), until Ctrl-C or --duration. The cell
// comes from a scenario (default: the IRB120 fingerprint cell with its defaults) with --set
// overrides; the run folder (--out) gets log.csv and controller_log.txt.
#include <string>
#include <vector>

namespace testbed::app {

struct VirtualAbbRequest {
  std::string host = "127.0.0.1";  // RWS served here, EGM sent from here
  int rws_port = 80;               // 0: a free one
  int egm_port = 0;                // the controller's own UDP port (0: a free one)
  std::string pc_host = "127.0.0.1";
  int pc_port = 6510;  // the PC's EGM port (--egm-port)
  int sample_rate_ms = 4;
  std::string out_dir = "renders/virtual_abb";
  std::string scenario_file;  // the cell's scenario (empty: cell irb120_fingerprint, defaults)
  std::vector<std::string> overrides;
  std::vector<std::string> faults;  // KIND@SECONDS[:ARG]
  std::string user = "Default User";
  std::string password = "robotics";
  double duration_s = 0.0;  // 0: until Ctrl-C
};

int virtual_abb_command(const VirtualAbbRequest& request);

}  // namespace testbed::app
