#include "eval/gnuplot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "core/error.h"

namespace smart {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Runs gnuplot on script; the PNG is written beside its name and renamed when complete.
void runGnuplot(const std::filesystem::path& png, const std::string& script_body,
                const std::vector<std::vector<double>>& columns) {
  namespace fs = std::filesystem;
  const fs::path tmp_png = png.parent_path() / ("." + png.filename().string() + ".partial");
  const fs::path data = png.parent_path() / ("." + png.stem().string() + ".dat");
  const fs::path script = png.parent_path() / ("." + png.stem().string() + ".gp");
  {
    std::ofstream d(data);
    const size_t rows = columns.empty() ? 0 : columns.front().size();
    for (size_t r = 0; r < rows; ++r) {
      for (size_t c = 0; c < columns.size(); ++c) d << (c ? " " : "") << columns[c][r];
      d << "\n";
    }
  }
  {
    std::ofstream g(script);
    // noenhanced: a scene's name (walking_person) is printed as it is, its '_' no subscript.
    g << "set terminal pngcairo size 720,480 font 'DejaVu Sans,11' noenhanced\n"
      << "set output " << quoted(tmp_png.string()) << "\n"
      << "datafile = " << quoted(data.string()) << "\n"
      << "set grid\n"
      << script_body;
  }
  const std::string command = "gnuplot " + quoted(script.string()) + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  require(pipe != nullptr, "cannot run gnuplot (install gnuplot-nox: scripts/setup)");
  std::string output;
  char buf[256];
  while (fgets(buf, sizeof buf, pipe)) output += buf;
  const int rc = pclose(pipe);
  std::error_code ec;
  fs::remove(data, ec);
  fs::remove(script, ec);
  if (rc != 0) {
    fs::remove(tmp_png, ec);
    for (char& c : output)
      if (c == '\n') c = ' ';
    throw SmartError("gnuplot failed for " + png.string() +
                     " (is gnuplot-nox installed? scripts/setup): " + output);
  }
  fs::rename(tmp_png, png, ec);
  require(!ec, "cannot rename the plot to " + png.string());
}

}  // namespace

void plotHistogram(const std::filesystem::path& png, const std::vector<double>& values, int bins,
                   const PlotLabels& labels, double mark) {
  if (values.empty()) return;
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  const double lo = std::min(0.0, *lo_it),
               hi = std::max(*hi_it, std::isfinite(mark) ? mark * 1.2 : *hi_it);
  const double width = (hi - lo) / std::max(1, bins) + 1e-12;
  std::string body = "set title " + quoted(labels.title) + "\nset xlabel " + quoted(labels.x) +
                     "\nset ylabel " + quoted(labels.y) + "\nset style fill solid 0.6\n" +
                     "set boxwidth " + std::to_string(width * 0.9) +
                     "\nbin(x) = " + std::to_string(lo) + " + " + std::to_string(width) +
                     " * (floor((x - " + std::to_string(lo) + ") / " + std::to_string(width) +
                     ") + 0.5)\nset xrange [" + std::to_string(lo) + ":" +
                     std::to_string(hi + width) + "]\nset yrange [0:*]\n";
  if (std::isfinite(mark))
    body += "set arrow from " + std::to_string(mark) + ", graph 0 to " + std::to_string(mark) +
            ", graph 1 nohead lw 2 lc rgb 'red'\n";
  body += "plot datafile using (bin($1)):(1.0) smooth freq with boxes lc rgb '#4477aa' notitle\n";
  runGnuplot(png, body, {values});
}

void plotScatterWithIdentity(const std::filesystem::path& png, const std::vector<double>& x,
                             const std::vector<double>& y, const PlotLabels& labels) {
  if (x.empty()) return;
  const std::string body =
      "set title " + quoted(labels.title) + "\nset xlabel " + quoted(labels.x) + "\nset ylabel " +
      quoted(labels.y) + "\nset key left top\n" +
      "plot datafile using 1:2 with points pt 7 ps 0.8 lc rgb '#4477aa' title 'fixations', "
      "x with lines lw 1 lc rgb 'red' title 'y = x'\n";
  runGnuplot(png, body, {x, y});
}

void plotBarsWithRange(const std::filesystem::path& png, const std::vector<std::string>& labels,
                       const std::vector<double>& values, const std::vector<double>& low,
                       const std::vector<double>& high, const PlotLabels& text) {
  require(
      labels.size() == values.size() && low.size() == values.size() && high.size() == values.size(),
      "plotBarsWithRange: one label, value, low and high per bar");
  if (std::none_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) return;
  bool nonNegative = true;
  for (const std::vector<double>* v : {&values, &low})
    for (double d : *v) nonNegative = nonNegative && !(d < 0);
  std::vector<double> x;
  std::string tics = "set xtics (";
  for (size_t i = 0; i < labels.size(); ++i) {
    x.push_back(static_cast<double>(i));
    tics += (i ? ", " : "") + quoted(labels[i]) + " " + std::to_string(i);
  }
  tics += ")\n";
  const std::string body =
      "set title " + quoted(text.title) + "\nset xlabel " + quoted(text.x) + "\nset ylabel " +
      quoted(text.y) + "\n" + tics + "set xrange [-0.6:" + std::to_string(labels.size() - 0.4) +
      "]\n" + (nonNegative ? "set yrange [0:*]\n" : "") +
      "set offsets 0, 0, graph 0.05, 0\nset style fill solid 0.6\nset boxwidth 0.6\n" +
      "plot datafile using 1:2 with boxes lc rgb '#4477aa' title 'mean over seeds', "
      "'' using 1:2:3:4 with yerrorbars pt 0 lc rgb 'black' title 'min to max'\n";
  runGnuplot(png, body, {x, values, low, high});
}

void plotLines(const std::filesystem::path& png, const std::vector<double>& x,
               const std::vector<std::pair<std::string, std::vector<double>>>& series,
               const PlotLabels& labels) {
  if (x.empty() || series.empty()) return;
  std::vector<std::vector<double>> columns = {x};
  std::string plot = "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    require(series[i].second.size() == x.size(), "plotLines: each series as long as x");
    columns.push_back(series[i].second);
    plot += (i ? ", " : "") + std::string(i ? "''" : "datafile") +
            " using 1:" + std::to_string(i + 2) + " with lines lw 1.5 title " +
            quoted(series[i].first);
  }
  const std::string body = "set title " + quoted(labels.title) + "\nset xlabel " +
                           quoted(labels.x) + "\nset ylabel " + quoted(labels.y) +
                           "\nset key outside bottom center horizontal\n" +
                           "set datafile missing 'nan'\n" + plot + "\n";
  runGnuplot(png, body, columns);
}

}  // namespace smart
