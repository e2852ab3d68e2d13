#include "dashboard/board_link.h"

#include <sys/stat.h>

#include <fstream>

#include "sim/error.h"

namespace lmsim::dashboard {

BoardLink::BoardLink(const BoardLinkOptions& opt) : opt_(opt), nano_(opt.bootloader_hex) {
  struct stat st;
  const bool kept = !opt_.flash_file.empty() && stat(opt_.flash_file.c_str(), &st) == 0;
  const std::string program = kept ? opt_.flash_file : opt_.program_hex;
  if (!program.empty()) nano_.mcu.load_hex(program);
  nano_.ir.set_mv(700, 700);  // a white floor, as lmsim board starts
  thread_ = std::thread([this] {
    nano_.run(
        [this] {
          apply_inputs();
          return !stop_;
        },
        PtyBoardOptions{});
  });
  try {
    serial_ = std::make_unique<SerialLink>(nano_.port());
  } catch (...) {
    stop_ = true;
    thread_.join();
    throw;
  }
}

BoardLink::~BoardLink() {
  serial_.reset();
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (opt_.flash_file.empty()) return;
  try {
    std::ofstream f(opt_.flash_file);
    if (f) nano_.write_flash_hex(f);
  } catch (const std::exception&) {  // a destructor: the flash file is best effort here
  }
}

std::string BoardLink::describe() const { return "bench board on " + nano_.port(); }

void BoardLink::set_ir_mv(int left_mv, int right_mv) {
  std::lock_guard<std::mutex> lock(mu_);
  pending_.ir_mv = std::make_pair(left_mv, right_mv);
}

void BoardLink::set_distance_cm(double cm) {
  std::lock_guard<std::mutex> lock(mu_);
  pending_.distance_cm = cm;
}

void BoardLink::set_button(bool down) {
  std::lock_guard<std::mutex> lock(mu_);
  pending_.button_down = down;
}

// On the board's thread, between slices.
void BoardLink::apply_inputs() {
  Inputs in;
  {
    std::lock_guard<std::mutex> lock(mu_);
    in = pending_;
    pending_ = Inputs{};
  }
  if (in.ir_mv) nano_.ir.set_mv(static_cast<uint16_t>(in.ir_mv->first), static_cast<uint16_t>(in.ir_mv->second));
  if (in.distance_cm) nano_.set_distance_cm(*in.distance_cm);
  if (in.button_down) nano_.button.set_down(*in.button_down);
}

}  // namespace lmsim::dashboard
