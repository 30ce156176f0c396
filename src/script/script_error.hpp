// The one error type of the script layer: "file:line: message" plus the Lua traceback.
#pragma once

#include <stdexcept>
#include <string>

namespace rainslide::script {

// A scenario script failed: a syntax or run-time error, an unknown parameter, the instruction
// budget or the memory cap. what() is always "file:line: message".
class ScriptError : public std::runtime_error {
 public:
  ScriptError(std::string message, std::string file, int line, std::string traceback);
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  // "stack traceback:\n\t..." as luaL_traceback writes it; may be empty (e.g. syntax errors).
  [[nodiscard]] const std::string& traceback() const { return traceback_; }
  // The message without the "file:line: " prefix.
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::string message_;
  std::string file_;
  int line_;
  std::string traceback_;
};

// A signal (ScenarioOptions::interrupt_requested) ended the script code that was running. Not a
// ScriptError: the script did nothing wrong, and the run ends as interrupted, not as failed.
// what(): "file:line: interrupted (SIGINT or SIGTERM) while this callback ran".
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Splits a Lua message "file:line: text" at its first ":<digits>: "; false when there is none.
bool split_location(const std::string& text, std::string& file, int& line, std::string& rest);

}  // namespace rainslide::script
