// A standalone gnuplot script: terminal chosen by the `term` variable, then the plot commands.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rainslide::exporter {

// Size and font of the default (pngcairo) output; svg uses the same pixels, pdfcairo inches.
struct ScriptStyle {
  int width = 1280;       // [pixels]
  int height = 800;       // [pixels]
  int font_size = 16;     // [points] readable on a slide
};

// gnuplot single-quoted string literal: backslashes stay literal, ' is doubled.
std::string gp_quote(std::string_view text);
// A number for a gnuplot expression, at full precision (see format_number); NaN as "NaN".
std::string gp_number(double value);

// The script opens with
//   if (!exists("term")) term = "pngcairo"
//   if (!exists("outbase")) outbase = "NAME"
// and sets the terminal and output by `term` (pngcairo/png -> NAME.png, svg -> NAME.svg,
// pdfcairo/pdf -> NAME.pdf, dumb/qt/wxt/x11 interactive, anything else NAME.<term>), so
// `gnuplot NAME.gp` and `gnuplot -e 'term="svg"' NAME.gp` both work from the script's folder.
// Text is UTF-8 and not "enhanced" (scenario names with '_' stay as they are).
class GnuplotScript {
 public:
  GnuplotScript(std::string name, std::string description, const ScriptStyle& style = {});

  // One command (or several lines) appended verbatim after the preamble.
  GnuplotScript& line(std::string_view command);
  GnuplotScript& comment(std::string_view text);
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] std::string str() const;
  // Writes the script through gnuplot-iostream (Gnuplot(">file")). Throws std::runtime_error
  // naming the file when it cannot be written.
  void write(const std::filesystem::path& file) const;

 private:
  std::string name_;
  std::string description_;
  ScriptStyle style_;
  std::vector<std::string> body_;
};

}  // namespace rainslide::exporter
