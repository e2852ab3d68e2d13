// The serial commands (docs/serial.md): one table of name, usage, number of
// words and handler, in flash. `help` lists it, `help CMD` gives a usage line,
// a wrong word count answers with the usage line, and each handler replies
// exactly once (cal white/black/auto and tune when their work is done).
//
//   char* words[3];
//   if (uint8_t n = console.take_line(words)) lm::Commands::run(app, n, words);
#pragma once
#include <stdint.h>

namespace lm {

class App;

struct Commands {
  // Runs the line split into n words (4: more than 3).
  static void run(App& app, uint8_t n, char* words[3]);

  // The handlers; a1/a2 are the words after the name (nullptr when absent).
  static void help(App& app, const char* a1, const char* a2);
  static void status(App& app, const char* a1, const char* a2);
  static void params(App& app, const char* a1, const char* a2);
  static void get(App& app, const char* a1, const char* a2);
  static void set(App& app, const char* a1, const char* a2);
  static void cal(App& app, const char* a1, const char* a2);
  static void save(App& app, const char* a1, const char* a2);
  static void load(App& app, const char* a1, const char* a2);
  static void defaults(App& app, const char* a1, const char* a2);
  static void go(App& app, const char* a1, const char* a2);
  static void stop(App& app, const char* a1, const char* a2);
  static void stream(App& app, const char* a1, const char* a2);
  static void tune(App& app, const char* a1, const char* a2);
  static void reset(App& app, const char* a1, const char* a2);
  static void test(App& app, const char* a1, const char* a2);

  // The lines that end a procedure or say why the robot stopped (the tick
  // queues them, the main loop prints them).
  static void say_stopped(App& app);
  static void say_test(App& app);

 private:
  static bool busy(const App& app);  // replies "ERR busy: ..." while something else runs
  static const char* cal_source_name(const App& app);
};

}  // namespace lm
