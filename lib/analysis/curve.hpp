#pragma once
// Tabulated curves y(x): digitised reference data and sampled series, with the
// interpolation and the distance measures the checks and figures compare them by.
#include <string>
#include <vector>

namespace softpair::analysis {

struct Curve {
  std::vector<double> x, y;  // x strictly increasing
};

// Reads "x, y" rows; lines starting with '#' are comments. Throws naming the
// file and line on a malformed row, and when x does not increase.
Curve readCurveCsv(const std::string& path);

// Linear interpolation; throws std::out_of_range outside [x.front(), x.back()].
double interpolate(const Curve& c, double x);

// Root-mean-square of model(x_i) - ref.y_i over the reference points with
// x_i <= x_max, `model` interpolated linearly. Throws if none of those points
// lies inside the model's range.
double rmsDifference(const Curve& model, const Curve& ref, double x_max);

}  // namespace softpair::analysis
