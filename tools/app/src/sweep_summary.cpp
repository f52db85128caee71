#include "dynobs/app/sweep_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "dynobs/io/csv.hpp"

namespace dynobs::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The jobs of one setting (the same values on every axis but the seed).
struct Group {
  std::vector<std::string> values;  ///< of the axes but the seed
  std::vector<std::size_t> jobs;
};

std::vector<Group> groups(const SweepPlan& plan) {
  std::vector<Group> out;
  std::map<std::vector<std::string>, std::size_t> index;
  for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
    std::vector<std::string> key;
    for (const auto& a : plan.axes)
      if (a != "seed") key.push_back(*find_setting(plan.jobs[i].settings, a));
    auto [it, fresh] = index.emplace(key, out.size());
    if (fresh) out.push_back(Group{key, {}});
    out[it->second].jobs.push_back(i);
  }
  return out;
}

std::size_t metric_index(const std::string& key) {
  const auto& keys = sweep_metric_keys();
  return static_cast<std::size_t>(std::find(keys.begin(), keys.end(), key) - keys.begin());
}

MeanInterval group_stats(const Group& g, const std::vector<JobResult>& results, std::size_t m) {
  std::vector<double> v;
  v.reserve(g.jobs.size());
  for (auto j : g.jobs) v.push_back(results[j].values.at(m));
  return mean_interval(v);
}

std::string cell(double v) {
  return std::isfinite(v) ? io::format_fixed(v, 6) : "null";
}

}  // namespace

double student_t975(int dof) {
  static const double table[30] = {12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912,
                                   2.364624,  2.306004, 2.262157, 2.228139, 2.200985, 2.178813,
                                   2.160369,  2.144787, 2.131450, 2.119905, 2.109816, 2.100922,
                                   2.093024,  2.085963, 2.079614, 2.073873, 2.068658, 2.063899,
                                   2.059539,  2.055529, 2.051831, 2.048407, 2.045230, 2.042272};
  if (dof < 1) return kNaN;
  if (dof <= 30) return table[dof - 1];
  const double z = 1.959963985, n = dof;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

MeanInterval mean_interval(const std::vector<double>& values) {
  MeanInterval s;
  double sum = 0;
  for (double x : values)
    if (std::isfinite(x)) {
      sum += x;
      ++s.n;
    }
  s.mean = s.n > 0 ? sum / s.n : kNaN;
  s.std = s.low = s.high = kNaN;
  if (s.n < 2) return s;
  double ss = 0;
  for (double x : values)
    if (std::isfinite(x)) ss += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(ss / (s.n - 1));
  const double half = student_t975(s.n - 1) * s.std / std::sqrt(static_cast<double>(s.n));
  s.low = s.mean - half;
  s.high = s.mean + half;
  return s;
}

const std::vector<std::string>& summary_metric_keys() {
  static const std::vector<std::string> keys = {"mota",
                                                "motp",
                                                "miss_rate",
                                                "fp_rate",
                                                "mismatch_rate",
                                                "position_error_mean",
                                                "velocity_error_mean"};
  return keys;
}

std::string summary_csv(const SweepPlan& plan, const std::vector<JobResult>& results) {
  std::ostringstream csv;
  bool first = true;
  for (const auto& a : plan.axes)
    if (a != "seed") {
      csv << (first ? "" : ",") << a;
      first = false;
    }
  csv << (first ? "" : ",") << "seeds";
  for (const auto& k : summary_metric_keys())
    csv << "," << k << "_mean," << k << "_std," << k << "_ci95_low," << k << "_ci95_high," << k
        << "_n";
  csv << "\n";
  for (const auto& g : groups(plan)) {
    for (const auto& v : g.values) csv << v << ",";
    csv << g.jobs.size();
    for (const auto& k : summary_metric_keys()) {
      const MeanInterval s = group_stats(g, results, metric_index(k));
      csv << "," << cell(s.mean) << "," << cell(s.std) << "," << cell(s.low) << "," << cell(s.high)
          << "," << s.n;
    }
    csv << "\n";
  }
  return csv.str();
}

std::string summary_text(const SweepPlan& plan, const std::vector<JobResult>& results) {
  auto pct = [](double v) {
    if (!std::isfinite(v)) return std::string("n/a");
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", 100 * v);
    return std::string(b);
  };
  std::ostringstream os;
  for (const auto& g : groups(plan)) {
    const MeanInterval s = group_stats(g, results, metric_index("mota"));
    std::string name;
    std::size_t i = 0;
    for (const auto& a : plan.axes)
      if (a != "seed") name += (name.empty() ? "" : ", ") + a + "=" + g.values[i++];
    os << "  " << name << ": MOTA " << pct(s.mean);
    if (s.n >= 2)
      os << " ± " << pct(s.std) << " %, 95 % interval [" << pct(s.low) << ", " << pct(s.high)
         << "]";
    else
      os << " %";
    os << " over " << s.n << (s.n == 1 ? " seed" : " seeds") << "\n";
  }
  return os.str();
}

}  // namespace dynobs::app
