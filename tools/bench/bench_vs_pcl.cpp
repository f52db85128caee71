// Stage by stage against PCL (and nanoflann), side by side on the same clouds: a frame of
// table2_pedestrians (`avia` preset, 24,000 samples per 0.1 s) as the pipeline sees it, frame 20
// of a 3 s recording. Each benchmark times dynobs' stage and its PCL counterpart alternately in
// the same iterations and reports both (ms per call) and ratio = PCL time / dynobs time (> 1:
// dynobs is faster).
//   build/tools/bench/bench_vs_pcl --benchmark_format=json --benchmark_out=F.json
// The counterparts do the same job, not always the same computation; each benchmark says how
// they differ, and checks that both find what the other finds where they must agree.
#include <benchmark/benchmark.h>
#include <pcl/features/moment_of_inertia_estimation.h>
#include <pcl/filters/uniform_sampling.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nanoflann.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_util.hpp"
#include "dynobs/app/run.hpp"
#include "dynobs/app/sensor_poses.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/scenario.hpp"
#include "dynobs/perception/dbscan.hpp"
#include "dynobs/perception/ground.hpp"
#include "dynobs/perception/motion.hpp"
#include "dynobs/perception/obb.hpp"
#include "dynobs/perception/pipeline.hpp"
#include "dynobs/perception/voxel_filter.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

/// The clouds of one frame, as the pipeline's stages get them.
struct Frame {
  dynobs::PipelineConfig config;
  std::vector<Eigen::Vector3f> raw;        // the scan's points (sensor frame), voxel filter input
  std::vector<Eigen::Vector3f> filtered;   // the filtered world cloud
  std::vector<int> ground_candidates;      // filtered points within 0.3 m of the ground (z = 0)
  std::vector<Eigen::Vector3f> above;      // filtered points not labelled ground: DBSCAN input
  std::vector<std::vector<int>> clusters;  // the pipeline's clusters (indices into filtered)
  std::vector<Eigen::Vector3f> reference;  // the filtered cloud 0.2 s earlier: kNN data
  dynobs::Pose reference_pose;
};

const Frame& frame() {
  static const Frame f = [] {
    Frame out;
    const dynobs::bench::ScratchDir tmp("dynobs-vs-pcl");
    auto s = dynobs::io::load_scenario(std::string(DYNOBS_SOURCE_DIR) +
                                       "/scenarios/table2_pedestrians.yaml");
    dynobs::io::set_scenario_value(s, "sensor.preset", "avia");
    dynobs::io::set_scenario_value(s, "duration", "3");
    dynobs::app::RunOptions o;
    o.method = "dynobs";
    o.progress = false;
    o.out_dir = (tmp.path() / "rec").string();
    dynobs::app::run_scenario(s, o);
    const dynobs::io::RecordingReader rec(o.out_dir);
    const dynobs::Trajectory poses = dynobs::app::sensor_trajectory(
        rec.poses(), dynobs::app::PoseOptions{}, o.out_dir + "/poses.txt");
    out.config = dynobs::app::pipeline_config(s, o);
    dynobs::Pipeline p(out.config);
    const std::size_t target = 20, back = 2;
    for (std::size_t i = 0; i <= target && i < rec.size(); ++i) {
      const dynobs::Scan scan = rec.frame(i);
      const dynobs::FrameResult r = p.process(scan, poses);
      if (i + back == target) {
        out.reference = r.cloud;
        out.reference_pose = poses.at(r.time);
      }
      if (i != target) continue;
      out.raw = scan.points;
      out.filtered = r.cloud;
      for (std::size_t k = 0; k < r.cloud.size(); ++k) {
        if (r.cloud[k].z() < 0.3f) out.ground_candidates.push_back(static_cast<int>(k));
        if (r.point_label[k] != dynobs::PointLabel::Ground) out.above.push_back(r.cloud[k]);
      }
      for (const auto& c : r.clusters) out.clusters.push_back(c.indices);
    }
    if (out.filtered.empty() || out.reference.empty())
      throw std::runtime_error("bench_vs_pcl: the recording gave no frame 20");
    return out;
  }();
  return f;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const std::vector<Eigen::Vector3f>& pts,
                                           const std::vector<int>* idx = nullptr) {
  auto c = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const std::size_t n = idx ? idx->size() : pts.size();
  c->reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = pts[idx ? static_cast<std::size_t>((*idx)[i]) : i];
    c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  return c;
}

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// Runs `ours` and each of `theirs` once per iteration, alternately, and reports per-call ms and
/// PCL / dynobs ratios under `names`.
template <typename Ours, typename... Theirs>
void compare(benchmark::State& state, const std::vector<std::string>& names, Ours&& ours,
             Theirs&&... theirs) {
  double t_ours = 0;
  std::vector<double> t_theirs(sizeof...(theirs), 0.0);
  for (auto _ : state) {
    auto t0 = Clock::now();
    ours();
    t_ours += ms_since(t0);
    std::size_t k = 0;
    (
        [&] {
          const auto t1 = Clock::now();
          theirs();
          t_theirs[k++] += ms_since(t1);
        }(),
        ...);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["dynobs_ms"] = t_ours / n;
  for (std::size_t k = 0; k < t_theirs.size(); ++k) {
    state.counters[names[k] + "_ms"] = t_theirs[k] / n;
    state.counters[names[k] + "_ratio"] = t_theirs[k] / t_ours;
  }
}

// Voxel filter: dynobs keeps the point nearest each voxel's centre (a raw point); VoxelGrid
// outputs each voxel's centroid (a new point), UniformSampling the point nearest the voxel centre.
void BM_Voxel(benchmark::State& state) {
  const Frame& f = frame();
  const auto cloud = to_pcl(f.raw);
  const float leaf = static_cast<float>(f.config.voxel.voxel_size);
  std::size_t ours_n = 0, grid_n = 0, uniform_n = 0;
  compare(
      state, {"pcl_voxelgrid", "pcl_uniformsampling"},
      [&] { ours_n = dynobs::voxel_center_filter(f.raw, f.config.voxel).size(); },
      [&] {
        pcl::VoxelGrid<pcl::PointXYZ> vg;
        vg.setInputCloud(cloud);
        vg.setLeafSize(leaf, leaf, leaf);
        pcl::PointCloud<pcl::PointXYZ> out;
        vg.filter(out);
        grid_n = out.size();
      },
      [&] {
        pcl::UniformSampling<pcl::PointXYZ> us;
        us.setInputCloud(cloud);
        us.setRadiusSearch(leaf);
        pcl::PointCloud<pcl::PointXYZ> out;
        us.filter(out);
        uniform_n = out.size();
      });
  state.counters["points_in"] = static_cast<double>(f.raw.size());
  state.counters["dynobs_out"] = static_cast<double>(ours_n);
  state.counters["voxelgrid_out"] = static_cast<double>(grid_n);
  state.counters["uniformsampling_out"] = static_cast<double>(uniform_n);
}

// Ground plane: dynobs runs RANSAC hypotheses within max_tilt_deg of vertical, a least-squares
// refit and a local-normal check; SACSegmentation (perpendicular plane, the same threshold, tilt
// and iteration limit) stops early once 99 % sure, and refits its coefficients. The argument is
// the stopping confidence of both, in percent: 99 is PCL's default and dynobs'
// ground.confidence = 0.99; 0 runs all max_iterations hypotheses in both (dynobs' default,
// PCL's probability 1), so the two do the same work.
void BM_Ground(benchmark::State& state) {
  const Frame& f = frame();
  const auto cloud = to_pcl(f.filtered, &f.ground_candidates);
  dynobs::GroundConfig g = f.config.ground;
  g.confidence = static_cast<double>(state.range(0)) / 100.0;
  int ours_inliers = 0, ours_hypotheses = 0, pcl_inliers = 0;
  compare(
      state, {"pcl_sacsegmentation"},
      [&] {
        const dynobs::GroundPlane plane =
            dynobs::fit_ground_plane(f.filtered, f.ground_candidates, g);
        ours_inliers = plane.inliers;
        ours_hypotheses = plane.hypotheses;
      },
      [&] {
        pcl::SACSegmentation<pcl::PointXYZ> seg;
        seg.setOptimizeCoefficients(true);
        seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
        seg.setAxis(Eigen::Vector3f::UnitZ());
        seg.setEpsAngle(g.max_tilt_deg * M_PI / 180.0);
        seg.setMethodType(pcl::SAC_RANSAC);
        seg.setDistanceThreshold(g.inlier_threshold);
        seg.setMaxIterations(g.max_iterations);
        seg.setProbability(g.confidence > 0.0 ? g.confidence : 1.0);
        seg.setInputCloud(cloud);
        pcl::PointIndices inliers;
        pcl::ModelCoefficients coefficients;
        seg.segment(inliers, coefficients);
        pcl_inliers = static_cast<int>(inliers.indices.size());
      });
  state.counters["candidates"] = static_cast<double>(f.ground_candidates.size());
  state.counters["dynobs_inliers"] = ours_inliers;
  state.counters["dynobs_hypotheses"] = ours_hypotheses;
  state.counters["pcl_inliers"] = pcl_inliers;
}

// Clustering: DBSCAN (core points need minPts neighbours within eps) against
// EuclideanClusterExtraction (single linkage within eps, clusters of at least minPts points, with
// its own kd-tree built per call as a user of it must).
void BM_Cluster(benchmark::State& state) {
  const Frame& f = frame();
  const auto cloud = to_pcl(f.above);
  const dynobs::DbscanConfig& d = f.config.dbscan;
  int ours_n = 0, pcl_n = 0;
  compare(
      state, {"pcl_euclideanclusters"}, [&] { ours_n = dynobs::dbscan(f.above, d).num_clusters; },
      [&] {
        auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
        tree->setInputCloud(cloud);
        pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
        ec.setClusterTolerance(d.eps);
        ec.setMinClusterSize(d.min_pts);
        ec.setSearchMethod(tree);
        ec.setInputCloud(cloud);
        std::vector<pcl::PointIndices> clusters;
        ec.extract(clusters);
        pcl_n = static_cast<int>(clusters.size());
      });
  state.counters["points"] = static_cast<double>(f.above.size());
  state.counters["dynobs_clusters"] = ours_n;
  state.counters["pcl_clusters"] = pcl_n;
}

/// nanoflann's view of a point vector.
struct Adaptor {
  const std::vector<Eigen::Vector3f>& pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};
using NanoTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>, Adaptor, 3>;

// Nearest neighbour of every current point in the reference cloud (Algorithm 2's query), index
// build included: dynobs' ReferenceCloud (hashed grid, search_radius cells; also builds its 2-D
// occlusion index) against KdTreeFLANN and nanoflann. Where dynobs finds a neighbour within the
// search radius, all three must find the same distance (`disagreements` counts those that do not).
void BM_Nearest(benchmark::State& state) {
  const Frame& f = frame();
  const dynobs::MotionConfig& m = f.config.motion;
  const auto ref_cloud = to_pcl(f.reference);
  std::vector<float> ours(f.filtered.size()), flann(f.filtered.size()), nano(f.filtered.size());
  compare(
      state, {"pcl_kdtreeflann", "nanoflann"},
      [&] {
        const dynobs::ReferenceCloud ref(0.0, f.reference_pose, f.reference, m);
        for (std::size_t i = 0; i < f.filtered.size(); ++i)
          ours[i] = dynobs::nearest_distance(ref, f.filtered[i], m);
      },
      [&] {
        pcl::KdTreeFLANN<pcl::PointXYZ> tree;
        tree.setInputCloud(ref_cloud);
        std::vector<int> idx(1);
        std::vector<float> d2(1);
        for (std::size_t i = 0; i < f.filtered.size(); ++i) {
          const auto& p = f.filtered[i];
          flann[i] = tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 1, idx, d2) > 0
                         ? std::sqrt(d2[0])
                         : INFINITY;
        }
      },
      [&] {
        const Adaptor a{f.reference};
        const NanoTree tree(3, a, nanoflann::KDTreeSingleIndexAdaptorParams(10));
        for (std::size_t i = 0; i < f.filtered.size(); ++i) {
          std::uint32_t idx = 0;
          float d2 = 0;
          nano[i] =
              tree.knnSearch(f.filtered[i].data(), 1, &idx, &d2) > 0 ? std::sqrt(d2) : INFINITY;
        }
      });
  // dynobs' index build alone (the grid and the 2-D occlusion index), for the split.
  const int builds = 20;
  const auto t0 = Clock::now();
  for (int b = 0; b < builds; ++b) {
    const dynobs::ReferenceCloud ref(0.0, f.reference_pose, f.reference, m);
    benchmark::DoNotOptimize(ref.grid().cell_count());
  }
  state.counters["dynobs_build_ms"] = ms_since(t0) / builds;
  int disagree = 0;
  for (std::size_t i = 0; i < ours.size(); ++i)
    if (std::isfinite(ours[i]) &&
        (std::abs(ours[i] - flann[i]) > 1e-5f || std::abs(ours[i] - nano[i]) > 1e-5f))
      ++disagree;
  state.counters["queries"] = static_cast<double>(f.filtered.size());
  state.counters["reference_points"] = static_cast<double>(f.reference.size());
  state.counters["disagreements"] = disagree;
}

// Oriented boxes of every cluster of the frame: dynobs' PCA box (extents in the eigenvector frame)
// against MomentOfInertiaEstimation's OBB (which also computes moments and eccentricity).
void BM_Obb(benchmark::State& state) {
  const Frame& f = frame();
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> clouds;
  for (const auto& c : f.clusters) clouds.push_back(to_pcl(f.filtered, &c));
  double ours_volume = 0, pcl_volume = 0;
  compare(
      state, {"pcl_momentofinertia"},
      [&] {
        ours_volume = 0;
        for (const auto& c : f.clusters) {
          const dynobs::Obb b = dynobs::fit_obb(f.filtered, c, f.config.obb);
          ours_volume += b.size.prod();
        }
      },
      [&] {
        pcl_volume = 0;
        for (const auto& c : clouds) {
          pcl::MomentOfInertiaEstimation<pcl::PointXYZ> est;
          est.setInputCloud(c);
          est.compute();
          pcl::PointXYZ lo, hi, centre;
          Eigen::Matrix3f rot;
          est.getOBB(lo, hi, centre, rot);
          pcl_volume += static_cast<double>(hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
        }
      });
  state.counters["clusters"] = static_cast<double>(f.clusters.size());
  state.counters["dynobs_volume_m3"] = ours_volume;
  state.counters["pcl_volume_m3"] = pcl_volume;
}

BENCHMARK(BM_Voxel)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ground)->ArgName("confidence_pct")->Arg(0)->Arg(99)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cluster)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Nearest)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Obb)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
