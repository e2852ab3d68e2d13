// `lmsim board` inside the dashboard: a simulated Nano (Optiboot, the
// robot's sensors and button wired as on the robot) on a pty, running in its
// own thread at wall-clock pace, reached through that pty like a real robot
// (SerialLink: opening it resets the board, the link waits for the banner).
// Its flash comes from flash_file if that exists (as `lmsim board
// --flash-file` and `make flash PORT=...` left it), else from the firmware's
// hex; at the end it is written back to flash_file. The bench's inputs (IR
// millivolts, what the sonar sees, the button) are set from the page.
//
//   lmsim::dashboard::BoardLink bench(board_options);
//   bench.set_ir_mv(3900, 700);        // left sensor over the line
//   bench.pump(10000, &lines);
#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "dashboard/robot_link.h"
#include "dashboard/serial_link.h"
#include "sim/board_pty.h"

namespace lmsim::dashboard {

struct BoardLinkOptions {
  std::string bootloader_hex;  // Optiboot for the boot section
  std::string program_hex;     // the application when there is no flash_file yet
  std::string flash_file;      // optional: kept between runs
};

class BoardLink : public RobotLink {
 public:
  explicit BoardLink(const BoardLinkOptions& opt);  // throws SimError (bad hex, no pty)
  ~BoardLink() override;                           // stops the board, writes flash_file
  BoardLink(const BoardLink&) = delete;
  BoardLink& operator=(const BoardLink&) = delete;

  std::string describe() const override;
  void pump(int64_t slice_us, std::vector<LinkLine>* out) override { serial_->pump(slice_us, out); }
  bool ready() const override { return serial_->ready(); }
  void send(const std::string& line) override { serial_->send(line); }
  std::string condition() const override { return serial_->condition(); }

  // Taken by the board's thread after its next slice (250 us).
  void set_ir_mv(int left_mv, int right_mv);
  void set_distance_cm(double cm);  // < 0: no echo
  void set_button(bool down);

 private:
  struct Inputs {
    std::optional<std::pair<int, int>> ir_mv;
    std::optional<double> distance_cm;
    std::optional<bool> button_down;
  };
  void apply_inputs();

  BoardLinkOptions opt_;
  PtyBoard nano_;
  std::mutex mu_;
  Inputs pending_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::unique_ptr<SerialLink> serial_;
};

}  // namespace lmsim::dashboard
