// Records what the firmware prints to a file `lmsim replay --expect-match`
// reads back. The session sends `stream on` as recording starts; the file
// begins at the firmware's "OK stream on", so it holds the parameter dump and
// the header before the first row, then every line as it came (replies to
// `set` included: replay applies them where they were made).
//
//   lmsim::dashboard::Recorder rec;
//   std::string why;
//   if (!rec.start("run.log", &why)) complain(why);
//   rec.line("OK stream on");  rec.line("# tick_ms=20"); ...
//   lmsim::dashboard::Recorder::Summary s = rec.stop();   // s.rows
#pragma once
#include <stddef.h>

#include <fstream>
#include <string>

namespace lmsim::dashboard {

class Recorder {
 public:
  struct Summary {
    std::string path;
    size_t lines = 0, rows = 0;
  };
  // Creates (truncates) path; false with the reason when it cannot.
  bool start(const std::string& path, std::string* error);
  void line(const std::string& text);  // written once "OK stream on" has come
  Summary stop();
  bool active() const { return file_.is_open(); }
  const std::string& path() const { return summary_.path; }

 private:
  std::ofstream file_;
  bool begun_ = false;
  Summary summary_;
};

}  // namespace lmsim::dashboard
