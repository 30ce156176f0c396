// ScriptError and the parsing of Lua's "file:line: message" convention.
#include "script/script_error.hpp"

#include <cctype>

namespace rainslide::script {

ScriptError::ScriptError(std::string message, std::string file, int line, std::string traceback)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + message),
      message_(std::move(message)),
      file_(std::move(file)),
      line_(line),
      traceback_(std::move(traceback)) {}

bool split_location(const std::string& text, std::string& file, int& line, std::string& rest) {
  for (std::size_t colon = text.find(':'); colon != std::string::npos;
       colon = text.find(':', colon + 1)) {
    std::size_t end = colon + 1;
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
    if (end == colon + 1 || end + 1 >= text.size() + 1 || end >= text.size() || text[end] != ':')
      continue;
    if (colon == 0 || end - colon > 10) continue;
    file = text.substr(0, colon);
    line = std::stoi(text.substr(colon + 1, end - colon - 1));
    rest = text.substr(end + 1);
    if (!rest.empty() && rest.front() == ' ') rest.erase(0, 1);
    return true;
  }
  return false;
}

}  // namespace rainslide::script
