// The dynobs Python module: the perception pipeline on numpy arrays, recording directories,
// perceiving and scoring files. Arrays in and out are numpy; errors are Python exceptions with the
// C++ message (ValueError for bad arguments, RuntimeError for bad files).
//
//   rec = dynobs.read_recording("rec")            # frames, poses, meta, gt of a recording
//   pipe = dynobs.Pipeline({"dbscan.eps": 0.3})   # perception parameters as in --param
//   out = pipe.process(points, times, poses, stamp=s)  # tracks and per-point labels as arrays
//   dynobs.perceive("rec", "tracks.csv")          # dynobs perceive
//   dynobs.score("rec/gt.csv", "tracks.csv")      # dynobs score (CLEAR MOT), as a dict
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dynobs/app/perceive.hpp"
#include "dynobs/app/score.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/perception/pipeline.hpp"

namespace py = pybind11;

namespace {

using dynobs::Pose;

// The columns of a track array (one row per track), in tracks.csv's order after frame,time.
constexpr const char* kTrackColumns =
    "id,label,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz (label: 0 static, 1 dynamic, 2 uncertain)";

// Parameter values as the text --param takes (True -> true, 0.3 -> 0.3).
std::vector<std::pair<std::string, std::string>> param_texts(const py::dict& params) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [k, v] : params) {
    std::string text;
    if (py::isinstance<py::bool_>(v))
      text = v.cast<bool>() ? "true" : "false";
    else
      text = py::str(v).cast<std::string>();
    out.emplace_back(py::str(k).cast<std::string>(), text);
  }
  return out;
}

py::array_t<double> track_array(const std::vector<dynobs::Track>& tracks) {
  py::array_t<double> a({static_cast<py::ssize_t>(tracks.size()), py::ssize_t{15}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const dynobs::Track& t = tracks[i];
    const Eigen::Quaterniond q(t.box.axes);
    const double row[15] = {static_cast<double>(t.id),
                            static_cast<double>(t.label),
                            t.box.center.x(),
                            t.box.center.y(),
                            t.box.center.z(),
                            t.velocity.x(),
                            t.velocity.y(),
                            t.velocity.z(),
                            q.w(),
                            q.x(),
                            q.y(),
                            q.z(),
                            t.box.size.x(),
                            t.box.size.y(),
                            t.box.size.z()};
    for (py::ssize_t c = 0; c < 15; ++c) m(static_cast<py::ssize_t>(i), c) = row[c];
  }
  return a;
}

// Poses as an (N, 8) array: t, x, y, z, qw, qx, qy, qz.
py::array_t<double> pose_array(const std::vector<Pose>& poses) {
  py::array_t<double> a({static_cast<py::ssize_t>(poses.size()), py::ssize_t{8}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose& p = poses[i];
    const double row[8] = {p.t, p.p.x(), p.p.y(), p.p.z(), p.q.w(), p.q.x(), p.q.y(), p.q.z()};
    for (py::ssize_t c = 0; c < 8; ++c) m(static_cast<py::ssize_t>(i), c) = row[c];
  }
  return a;
}

template <typename T>
py::array_t<T> vector_array(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<float> points_array(const std::vector<Eigen::Vector3f>& points) {
  py::array_t<float> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (py::ssize_t c = 0; c < 3; ++c) m(static_cast<py::ssize_t>(i), c) = points[i][c];
  return a;
}

/// A recording directory, read as dynobs perceive reads it.
class Recording {
 public:
  explicit Recording(const std::string& dir) : rec_(dir) {}
  std::size_t size() const { return rec_.size(); }
  py::array_t<double> stamps() const {
    std::vector<double> s;
    for (const auto& f : rec_.frames()) s.push_back(f.stamp);
    return vector_array(s);
  }
  py::array_t<double> poses() const { return pose_array(rec_.poses()); }
  std::map<std::string, std::string> meta() const { return rec_.meta(); }
  std::vector<std::string> notes() const { return rec_.notes(); }
  bool has_gt() const { return rec_.has_gt(); }
  py::dict frame(std::size_t i) const {
    if (i >= rec_.size())
      throw py::index_error("frame " + std::to_string(i) + " of " + std::to_string(rec_.size()));
    const dynobs::Scan s = rec_.frame(i);
    py::dict d;
    d["index"] = s.index;
    d["stamp"] = s.stamp;
    d["points"] = points_array(s.points);
    d["time"] = vector_array(s.time);
    d["label"] = vector_array(s.label);
    return d;
  }
  py::dict gt() const {
    std::vector<double> frame, time, x, y, z, vx, vy, vz, sx, sy, sz;
    std::vector<int> id, visible;
    std::vector<bool> moving;
    for (const auto& r : rec_.gt()) {
      frame.push_back(r.frame);
      time.push_back(r.time);
      id.push_back(r.object.id);
      moving.push_back(r.object.moving);
      visible.push_back(r.object.visible_points);
      x.push_back(r.object.center.x());
      y.push_back(r.object.center.y());
      z.push_back(r.object.center.z());
      vx.push_back(r.object.velocity.x());
      vy.push_back(r.object.velocity.y());
      vz.push_back(r.object.velocity.z());
      sx.push_back(r.object.size.x());
      sy.push_back(r.object.size.y());
      sz.push_back(r.object.size.z());
    }
    py::dict d;
    d["frame"] = vector_array(frame);
    d["time"] = vector_array(time);
    d["id"] = vector_array(id);
    d["moving"] = py::array(py::cast(moving));
    d["visible_points"] = vector_array(visible);
    d["center"] = py::make_tuple(vector_array(x), vector_array(y), vector_array(z));
    d["velocity"] = py::make_tuple(vector_array(vx), vector_array(vy), vector_array(vz));
    d["size"] = py::make_tuple(vector_array(sx), vector_array(sy), vector_array(sz));
    return d;
  }

 private:
  dynobs::io::RecordingReader rec_;
};

/// The perception pipeline fed with arrays; keeps its state (and the poses given so far) between
/// calls.
class PyPipeline {
 public:
  PyPipeline(const py::dict& params, const std::string& method)
      : pipe_(dynobs::app::perception_config("", param_texts(params), method)) {}

  py::dict process(const py::array_t<float, py::array::c_style | py::array::forcecast>& points,
                   const py::array_t<float, py::array::c_style | py::array::forcecast>& times,
                   const py::array_t<double, py::array::c_style | py::array::forcecast>& poses,
                   double stamp) {
    if (points.ndim() != 2 || points.shape(1) != 3)
      throw py::value_error("points: expected an (N, 3) array (sensor frame, m)");
    if (times.ndim() != 1 || times.shape(0) != points.shape(0))
      throw py::value_error("times: expected N = " + std::to_string(points.shape(0)) +
                            " per-point times (s since stamp)");
    if (poses.ndim() != 2 || poses.shape(1) != 8)
      throw py::value_error("poses: expected an (M, 8) array of t, x, y, z, qw, qx, qy, qz");
    const auto pm = poses.unchecked<2>();
    for (py::ssize_t i = 0; i < poses.shape(0); ++i) {
      if (!trajectory_.empty() && pm(i, 0) <= trajectory_.end()) continue;  // seen already
      Pose p;
      p.t = pm(i, 0);
      p.p = Eigen::Vector3d(pm(i, 1), pm(i, 2), pm(i, 3));
      p.q = Eigen::Quaterniond(pm(i, 4), pm(i, 5), pm(i, 6), pm(i, 7)).normalized();
      trajectory_.push(p);
    }
    dynobs::Scan scan;
    scan.index = index_++;
    scan.stamp = stamp;
    const auto P = points.unchecked<2>();
    const auto T = times.unchecked<1>();
    for (py::ssize_t i = 0; i < points.shape(0); ++i) {
      scan.points.emplace_back(P(i, 0), P(i, 1), P(i, 2));
      scan.time.push_back(T(i));
    }
    dynobs::FrameResult r;
    try {
      r = pipe_.process(scan, trajectory_);
    } catch (const std::out_of_range& e) {
      throw py::value_error(e.what());
    }
    std::vector<std::uint8_t> labels, lost;
    for (const auto& t : r.tracks) lost.push_back(t.lost ? 1 : 0);
    for (auto l : r.point_label) labels.push_back(static_cast<std::uint8_t>(l));
    py::dict d;
    d["time"] = r.time;
    d["tracks"] = track_array(r.tracks);
    d["lost"] = vector_array(lost);
    d["cloud"] = points_array(r.cloud);
    d["labels"] = vector_array(labels);
    d["cluster"] = vector_array(r.cluster_id);
    return d;
  }

 private:
  dynobs::Pipeline pipe_;
  dynobs::Trajectory trajectory_;
  int index_ = 0;
};

}  // namespace

PYBIND11_MODULE(dynobs, m) {
  m.doc() = "dynobs: LiDAR dynamic-obstacle perception (the paper's pipeline), recordings, scoring";
  // std::invalid_argument becomes ValueError, std::out_of_range IndexError, the rest
  // RuntimeError (pybind11's translation).

  py::class_<Recording>(m, "Recording", "a recording directory (frames/, poses.txt, gt.csv, ...)")
      .def(py::init<const std::string&>(), py::arg("dir"))
      .def("__len__", &Recording::size)
      .def_property_readonly("stamps", &Recording::stamps, "frame start times (s)")
      .def_property_readonly("poses", &Recording::poses, "(M, 8): t, x, y, z, qw, qx, qy, qz")
      .def_property_readonly("meta", &Recording::meta, "meta.yaml as a dict of strings")
      .def_property_readonly("notes", &Recording::notes, "what the reader decided or assumed")
      .def_property_readonly("has_gt", &Recording::has_gt)
      .def("frame", &Recording::frame, py::arg("i"),
           "frame i: dict of index, stamp, points (N, 3) sensor frame, time (s since stamp), "
           "label (ground truth, may be empty)")
      .def("gt", &Recording::gt,
           "gt.csv as arrays: frame, time, id, moving, visible_points, "
           "center/velocity/size as (x, y, z) tuples");
  m.def(
      "read_recording", [](const std::string& dir) { return Recording(dir); }, py::arg("dir"),
      "opens a recording directory (RuntimeError naming the bad file)");

  py::class_<PyPipeline>(m, "Pipeline", "the perception pipeline, fed one scan at a time")
      .def(py::init<const py::dict&, const std::string&>(), py::arg("params") = py::dict(),
           py::arg("method") = "",
           "params: perception parameters as dynobs perceive --param takes them "
           "({'dbscan.eps': 0.3}); method: paper, baseline-nn, baseline-centroid-kf (default: the "
           "configured one)")
      .def("process", &PyPipeline::process, py::arg("points"), py::arg("times"), py::arg("poses"),
           py::arg("stamp") = 0.0,
           (std::string("one scan: points (N, 3) in the sensor frame, times (N) s since stamp, "
                        "poses (M, 8) t x y z qw qx qy qz of the sensor in the world covering "
                        "the scan (earlier calls' poses are kept). Returns a dict: time, tracks "
                        "(K, 15), every live track as tracks.csv has them, ") +
            kTrackColumns +
            ", lost (K) 1 for a track not matched this scan, cloud (P, 3) the filtered world "
            "cloud, labels (P) 0 ground 1 static 2 dynamic 3 "
            "uncertain 4 noise, cluster (P) id or -1")
               .c_str());

  m.def(
      "perceive",
      [](const std::string& recording, const std::string& tracks_csv, const py::dict& params,
         const std::string& method, const std::string& labels_dir) {
        dynobs::app::PerceiveOptions o;
        o.recording = recording;
        o.tracks_csv = tracks_csv;
        o.labels_dir = labels_dir;
        o.config = dynobs::app::perception_config("", param_texts(params), method);
        o.progress = o.notes = false;
        const auto r = dynobs::app::perceive_recording(o);
        py::dict d;
        d["frames"] = r.frames;
        d["track_rows"] = r.track_rows;
        d["skipped"] = r.skipped;
        d["extrapolated"] = r.extrapolated;
        d["warnings"] = r.warnings;
        return d;
      },
      py::arg("recording"), py::arg("tracks_csv"), py::arg("params") = py::dict(),
      py::arg("method") = "", py::arg("labels_dir") = "",
      "dynobs perceive RECORDING --out TRACKS_CSV: writes the tracks, returns what was done");

  m.def(
      "score",
      [](const std::string& gt, const std::string& tracks, double max_dist, int min_visible_points,
         bool motchallenge) {
        dynobs::app::ScoreOptions o;
        o.gt_csv = gt;
        o.tracks_csv = tracks;
        o.max_dist = max_dist;
        o.min_visible_points = min_visible_points;
        o.ignore_near_occluded = !motchallenge;
        const auto r = dynobs::app::score_files(o);
        py::dict d;
        d["mota"] = r.mot.mota;
        d["motp"] = r.mot.motp;
        d["miss_rate"] = r.mot.miss_rate;
        d["fp_rate"] = r.mot.fp_rate;
        d["mismatch_rate"] = r.mot.mismatch_rate;
        d["num_gt"] = r.mot.num_gt;
        d["num_matches"] = r.mot.num_matches;
        d["num_misses"] = r.mot.num_misses;
        d["num_fp"] = r.mot.num_fp;
        d["num_switches"] = r.mot.num_switches;
        return d;
      },
      py::arg("gt_csv"), py::arg("tracks_csv"), py::arg("max_dist") = 1.0,
      py::arg("min_visible_points") = 5, py::arg("motchallenge") = false,
      "dynobs score: CLEAR MOT of a tracks.csv against a gt.csv (T, K as dynobs run's defaults; "
      "motchallenge=True excuses no hypothesis, as py-motmetrics)");
}
