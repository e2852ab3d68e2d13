// The digital twin as the dashboard's robot: twin::LiveTwin run at wall-clock
// pace, `speed` times faster (the page shows the robot as it would drive).
// Besides the serial line it shows where the robot is, and it can be put
// back at the start.
//
//   lmsim::dashboard::TwinLink twin(options, 1.0);   // boots and calibrates first (about a second)
//   twin.pump(10000, &lines);                        // 10 ms of wall time, 10 ms simulated
//   twin.robot().pose();
#pragma once
#include <memory>

#include "dashboard/robot_link.h"
#include "sim/board_pty.h"
#include "sim/twin/twin.h"

namespace lmsim::dashboard {

class TwinLink : public RobotLink {
 public:
  TwinLink(const twin::TwinOptions& opt, double speed);
  std::string describe() const override;
  void pump(int64_t slice_us, std::vector<LinkLine>* out) override;
  bool ready() const override { return true; }
  void send(const std::string& line) override;
  std::string condition() const override { return ""; }

  const world::Robot& robot() const { return twin_.robot(); }
  const world::Track& track() const { return twin_.track(); }
  void place_at_start() { twin_.place_at_start(); }
  double time_s() const { return twin_.time_s(); }

 private:
  void take_lines(std::vector<LinkLine>* out);

  twin::LiveTwin twin_;
  std::string robot_name_;
  double speed_;
  WallPacer pacer_;
  uint64_t sim_us_ = 0;
  size_t next_line_ = 0;
};

}  // namespace lmsim::dashboard
