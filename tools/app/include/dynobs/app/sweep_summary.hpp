// The summary of a sweep, per setting (every axis but the seed): mean, sample standard deviation
// and the 95 % confidence interval of the mean over the seeds (Student's t), for the main metrics.
#pragma once

#include <string>
#include <vector>

#include "dynobs/app/sweep_results.hpp"

namespace dynobs::app {

/// Mean, sample standard deviation and 95 % confidence interval of the mean of n values; the
/// std and interval are NaN below two values, everything is NaN with none.
struct MeanInterval {
  double mean = 0, std = 0, low = 0, high = 0;
  int n = 0;
};

/// The 0.975 quantile of Student's t with `dof` >= 1 degrees of freedom (exact to 6 decimals up
/// to 30, a Cornish-Fisher expansion above, within 1e-5).
double student_t975(int dof);

/// The statistics of the finite values of `values` (NaN values are left out).
MeanInterval mean_interval(const std::vector<double>& values);

/// The metrics summarised, a subset of sweep_metric_keys().
const std::vector<std::string>& summary_metric_keys();

/// summary.csv: the axes but the seed, the number of seeds, then for each summary metric
/// M_mean, M_std, M_ci95_low, M_ci95_high, M_n; one row per setting in plan order; undefined
/// values as null.
std::string summary_csv(const SweepPlan& plan, const std::vector<JobResult>& results);

/// MOTA per setting as a readable table (mean ± std, [95 % interval], in %).
std::string summary_text(const SweepPlan& plan, const std::vector<JobResult>& results);

}  // namespace dynobs::app
