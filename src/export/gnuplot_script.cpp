// Building and writing standalone .gp scripts (written through gnuplot-iostream's file mode).
#include "export/gnuplot_script.hpp"

#include <gnuplot-iostream.h>

#include <algorithm>
#include <system_error>

#include "export/dat_file.hpp"

namespace rainslide::exporter {

std::string gp_quote(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') out += "''";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  out += '\'';
  return out;
}

std::string gp_number(double value) {
  const std::string s = format_number(value);
  if (s == "Inf") return "(1.0/0)";   // gnuplot has no infinity literal; 1/0 is undefined
  if (s == "-Inf") return "(-1.0/0)";
  if (s == "NaN") return "NaN";
  // Integral values: make gnuplot treat them as reals (1/2 would be integer division).
  if (s.find_first_of(".eE") == std::string::npos) return s + ".0";
  return s;
}

GnuplotScript::GnuplotScript(std::string name, std::string description, const ScriptStyle& style)
    : name_(std::move(name)), description_(std::move(description)), style_(style) {}

GnuplotScript& GnuplotScript::line(std::string_view command) {
  body_.emplace_back(command);
  return *this;
}

GnuplotScript& GnuplotScript::comment(std::string_view text) {
  body_.push_back("# " + std::string(text));
  return *this;
}

std::string GnuplotScript::str() const {
  const std::string w = std::to_string(style_.width), h = std::to_string(style_.height);
  const std::string fnt = "font \"," + std::to_string(style_.font_size) + "\"";
  // pdf: the same aspect ratio, 1280 px ~ 10 in, font scaled to match.
  const double inch_w = style_.width / 128.0, inch_h = style_.height / 128.0;
  const std::string pdf_font =
      "font \"," + std::to_string(std::max(6, style_.font_size * 3 / 4)) + "\"";
  std::string s;
  s += "# " + name_ + ".gp: " + description_ + "\n";
  s += "# Re-draw from this folder: gnuplot " + name_ + ".gp    (writes " + name_ + ".png)\n";
  s += "# Other outputs: gnuplot -e 'term=\"svg\"' " + name_ +
       ".gp   (svg, pdfcairo, pngcairo, dumb, qt, wxt, x11)\n";
  s += "if (!exists(\"term\")) term = \"pngcairo\"\n";
  s += "if (!exists(\"outbase\")) outbase = \"" + name_ + "\"\n";
  s += "set encoding utf8\n";
  // Nested else blocks: gnuplot 5.4 has no "else if".
  s += "if (term eq \"pngcairo\" || term eq \"png\") {\n";
  s += "  set terminal pngcairo size " + w + "," + h + " " + fnt + " noenhanced linewidth 1.5\n";
  s += "  set output outbase.\".png\"\n";
  s += "} else { if (term eq \"svg\") {\n";
  s += "  set terminal svg size " + w + "," + h + " " + fnt +
       " noenhanced linewidth 1.5 background rgb \"white\"\n";
  s += "  set output outbase.\".svg\"\n";
  s += "} else { if (term eq \"pdfcairo\" || term eq \"pdf\") {\n";
  s += "  set terminal pdfcairo size " + gp_number(inch_w) + "in," + gp_number(inch_h) + "in " +
       pdf_font + " noenhanced linewidth 1.5\n";
  s += "  set output outbase.\".pdf\"\n";
  s += "} else { if (term eq \"dumb\" || term eq \"qt\" || term eq \"wxt\" || term eq \"x11\") {\n";
  s += "  eval \"set terminal \".term\n";
  s += "} else {\n";
  s += "  eval \"set terminal \".term\n";
  s += "  set output outbase.\".\".term\n";
  s += "} } } }\n";
  s += "set datafile commentschars \"#\"\n";
  s += "set datafile missing \"NaN\"\n";
  s += "set grid lc rgb \"#b8b8b8\" dt 3\n";
  s += "set border lw 1.2\n";
  s += "set key box opaque samplen 2 spacing 1.1 Left reverse\n";
  // Okabe-Ito colours: distinguishable with colour-vision deficiencies and in greyscale.
  s += "set linetype 1 lc rgb \"#0072B2\" lw 2 pt 7\n";
  s += "set linetype 2 lc rgb \"#D55E00\" lw 2 pt 9\n";
  s += "set linetype 3 lc rgb \"#009E73\" lw 2 pt 5\n";
  s += "set linetype 4 lc rgb \"#CC79A7\" lw 2 pt 13\n";
  s += "set linetype 5 lc rgb \"#E69F00\" lw 2 pt 11\n";
  s += "set linetype 6 lc rgb \"#56B4E9\" lw 2 pt 3\n";
  s += "set linetype 7 lc rgb \"#000000\" lw 2 pt 1\n";
  s += "set linetype 8 lc rgb \"#999999\" lw 2 pt 2\n";
  s += "set linetype cycle 8\n";
  for (const auto& b : body_) s += b + "\n";
  s += "unset output\n";  // closes (and so completes) the file before gnuplot exits
  return s;
}

void GnuplotScript::write(const std::filesystem::path& file) const {
  const std::string text = str();
  try {
    std::string target = ">";  // gnuplot-iostream's file mode: the script is written, not run
    target += file.string();
    Gnuplot gp(target);
    gp << text;
    gp.flush();
    if (!gp) throw std::runtime_error(file.string() + ": write failed");
  } catch (const std::ios_base::failure& e) {
    throw std::runtime_error(file.string() + ": cannot open for writing (" + e.what() + ")");
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size != text.size())
    throw std::runtime_error(file.string() + ": write incomplete");
}

}  // namespace rainslide::exporter
