#include "analysis/curve.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace softpair::analysis {

Curve readCurveCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read curve " + path);
  Curve c;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    double x, y;
    char comma;
    if (!(ls >> x >> comma >> y) || comma != ',')
      throw std::runtime_error(path + ":" + std::to_string(n) + ": expected 'x, y'");
    if (!c.x.empty() && x <= c.x.back())
      throw std::runtime_error(path + ":" + std::to_string(n) + ": x does not increase");
    c.x.push_back(x);
    c.y.push_back(y);
  }
  if (c.x.empty()) throw std::runtime_error(path + ": no data rows");
  return c;
}

double interpolate(const Curve& c, double x) {
  if (c.x.empty() || x < c.x.front() || x > c.x.back()) throw std::out_of_range("interpolate: x outside the curve");
  const auto it = std::upper_bound(c.x.begin(), c.x.end(), x);
  if (it == c.x.end()) return c.y.back();
  const std::size_t i = std::size_t(it - c.x.begin());
  const double s = (x - c.x[i - 1]) / (c.x[i] - c.x[i - 1]);
  return (1 - s) * c.y[i - 1] + s * c.y[i];
}

double rmsDifference(const Curve& model, const Curve& ref, double x_max) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < ref.x.size(); ++i) {
    if (ref.x[i] > x_max || ref.x[i] < model.x.front() || ref.x[i] > model.x.back()) continue;
    const double d = interpolate(model, ref.x[i]) - ref.y[i];
    sum += d * d;
    ++n;
  }
  if (n == 0) throw std::invalid_argument("rmsDifference: no reference point inside the model's range");
  return std::sqrt(sum / n);
}

}  // namespace softpair::analysis
