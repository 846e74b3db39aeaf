// Plots for people through gnuplot (Debian's gnuplot-nox, pngcairo terminal): a histogram, an
// x-y scatter with the identity line, bars with ranges, written as PNG. Data go through a temporary
// file.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace smart {

struct PlotLabels {
  std::string title, x, y;
};

// Histogram of values with `bins` bins; a vertical line at `mark` when it is finite (a bar).
void plotHistogram(const std::filesystem::path& png, const std::vector<double>& values, int bins,
                   const PlotLabels& labels, double mark = NAN);

// Scatter of (x, y) with the line y = x.
void plotScatterWithIdentity(const std::filesystem::path& png, const std::vector<double>& x,
                             const std::vector<double>& y, const PlotLabels& labels);

// Bars of values (one per label, in order) with error bars from low to high (a range; NaN: none).
// Nothing is written when no value is finite.
void plotBarsWithRange(const std::filesystem::path& png, const std::vector<std::string>& labels,
                       const std::vector<double>& values, const std::vector<double>& low,
                       const std::vector<double>& high, const PlotLabels& labels_text);

// Lines of y against x, one per named series (each as long as x; NaN: a gap).
void plotLines(const std::filesystem::path& png, const std::vector<double>& x,
               const std::vector<std::pair<std::string, std::vector<double>>>& series,
               const PlotLabels& labels);

}  // namespace smart
