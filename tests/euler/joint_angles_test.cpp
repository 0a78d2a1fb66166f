// metric.joint_angles: the Grood & Suntay / ISB joint coordinate system on synthetic poses
// with known clinical angles (both sides, hip and knee), the fallback frames, and real
// running data against OpenSim's inverse kinematics.
#include <cmath>

#include <Eigen/Geometry>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include <kinelab/math/euler.hpp>
#include <kinelab/math/joint_coordinate_system.hpp>
#include <kinelab/math/rotation.hpp>

#include "metric_fixture.hpp"
#include "support/test_support.hpp"

namespace km = kinelab::math;
using kinelab::Value;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Clinical angles of one frame, deg.
struct Pose {
  Eigen::Vector3d hip;   // flexion, adduction, internal rotation
  Eigen::Vector3d knee;  // flexion, adduction, internal rotation
};

const std::vector<std::string> kLandmarks{
    "right_hip",     "left_hip",       "right_shoulder", "left_shoulder", "right_knee",      "left_knee",
    "right_ankle",   "left_ankle",     "right_toe",      "left_toe",      "right_knee_lat",  "right_knee_med",
    "left_knee_lat", "left_knee_med",  "right_ankle_lat", "right_ankle_med", "left_ankle_lat", "left_ankle_med"};

// The JCS angles (ZXY of the distal frame relative to the proximal one) for clinical angles.
Eigen::Matrix3d relative(const Eigen::Vector3d& jcs_rad) { return km::euler_to_matrix(km::EulerSequence::ZXY, jcs_rad); }

// Places a body whose pelvis frame is `pelvis` and whose legs have the given clinical angles.
void place_body(kinelab::Points3D& p, Eigen::Index f, const Eigen::Matrix3d& pelvis, const Eigen::Vector3d& mid_hips,
                const Pose& right, const Pose& left) {
  using kinelab::test::set_point;
  const Eigen::Vector3d z = pelvis.col(2), y = pelvis.col(1);
  set_point(p, "right_hip", f, mid_hips + 0.09 * z);
  set_point(p, "left_hip", f, mid_hips - 0.09 * z);
  set_point(p, "right_shoulder", f, mid_hips + 0.5 * y + 0.18 * z);
  set_point(p, "left_shoulder", f, mid_hips + 0.5 * y - 0.18 * z);
  for (const char* side : {"right", "left"}) {
    const bool r = std::string(side) == "right";
    const Pose& pose = r ? right : left;
    const double s = r ? 1.0 : -1.0;
    const Eigen::Vector3d hip = mid_hips + s * 0.09 * z;
    // hip: α = flexion, β = s · adduction, γ = s · rotation; knee: α = −flexion.
    const Eigen::Matrix3d femur = pelvis * relative(Eigen::Vector3d(pose.hip[0], s * pose.hip[1], s * pose.hip[2]) / kDeg);
    const Eigen::Matrix3d tibia =
        femur * relative(Eigen::Vector3d(-pose.knee[0], s * pose.knee[1], s * pose.knee[2]) / kDeg);
    const Eigen::Vector3d knee = hip - 0.42 * femur.col(1);
    const Eigen::Vector3d ankle = knee - 0.40 * tibia.col(1);
    const std::string n(side);
    set_point(p, n + "_knee", f, knee);
    set_point(p, n + "_knee_lat", f, knee + s * 0.05 * femur.col(2));
    set_point(p, n + "_knee_med", f, knee - s * 0.05 * femur.col(2));
    set_point(p, n + "_ankle", f, ankle);
    set_point(p, n + "_ankle_lat", f, ankle + s * 0.035 * tibia.col(2));
    set_point(p, n + "_ankle_med", f, ankle - s * 0.035 * tibia.col(2));
    set_point(p, n + "_toe", f, ankle + tibia * Eigen::Vector3d(0.15, -0.05, 0.0));
  }
}

Value role_map(const std::string& side, bool condyles, bool malleoli) {
  Value::Map m;
  if (condyles) {
    m.emplace_back("knee_lateral", Value(side + "_knee_lat"));
    m.emplace_back("knee_medial", Value(side + "_knee_med"));
  }
  if (malleoli) {
    m.emplace_back("ankle_lateral", Value(side + "_ankle_lat"));
    m.emplace_back("ankle_medial", Value(side + "_ankle_med"));
  }
  return Value(m);
}

struct Scene {
  std::shared_ptr<kinelab::Points3D> points;
  std::vector<Pose> right, left;
};

Scene random_scene(int frames, bool knee_pure_flexion, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scene s;
  s.points = kinelab::test::make_points(kLandmarks, frames, 100.0);
  for (int f = 0; f < frames; ++f) {
    auto pose = [&]() {
      Pose p;
      p.hip = Eigen::Vector3d(20 + 40 * u(rng), 15 * u(rng), 20 * u(rng));
      p.knee = Eigen::Vector3d(60 + 55 * u(rng), knee_pure_flexion ? 0.0 : 8 * u(rng), knee_pure_flexion ? 0.0 : 15 * u(rng));
      return p;
    };
    s.right.push_back(pose());
    s.left.push_back(pose());
    const Eigen::Matrix3d pelvis = km::euler_to_matrix(km::EulerSequence::YXZ, Eigen::Vector3d(0.3 * u(rng), 0.1 * u(rng), 0.2 * u(rng)));
    place_body(*s.points, f, pelvis, Eigen::Vector3d(0.01 * f, 0.95, 0.02), s.right.back(), s.left.back());
  }
  return s;
}

}  // namespace

TEST(JointAngles, GroodSuntayEqualsZXYOfTheRelativeRotation) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Matrix3d p = km::euler_to_matrix(km::EulerSequence::XYZ, Eigen::Vector3d(3 * u(rng), 1.5 * u(rng), 3 * u(rng)));
    const Eigen::Vector3d q(3 * u(rng), 1.4 * u(rng), 3 * u(rng));
    const auto jcs = km::grood_suntay_angles(p, p * relative(q), 1e-9);
    ASSERT_TRUE(jcs);
    EXPECT_LT((*jcs - q).cwiseAbs().maxCoeff(), 1e-12);
    const auto zxy = km::matrix_to_euler(km::EulerSequence::ZXY, p.transpose() * (p * relative(q)));
    EXPECT_LT((*jcs - zxy.angles_rad).cwiseAbs().maxCoeff(), 1e-12);
  }
  // e1 ∥ e3 (adduction ±90°): undefined.
  EXPECT_FALSE(km::grood_suntay_angles(Eigen::Matrix3d::Identity(), relative({0.2, std::numbers::pi / 2, 0.1}), 1e-9));
}

TEST(JointAngles, KnownClinicalAnglesBothSidesHipAndKnee) {
  const auto plugin = kinelab::test::stock_plugin("metric_joint_angles");
  const Scene s = random_scene(50, false, 5);
  for (const std::string side : {"right", "left"})
    for (const std::string joint : {"hip", "knee"}) {
      const auto run = plugin.run({{"joint", Value(joint)}, {"side", Value(side)}, {"landmarks", role_map(side, true, true)}},
                                  {{"points", s.points}});
      const std::string name = side + "_" + joint;
      double worst = 0.0;
      for (int f = 0; f < 50; ++f) {
        const Pose& pose = (side == "right" ? s.right : s.left)[static_cast<std::size_t>(f)];
        const Eigen::Vector3d& truth = joint == "hip" ? pose.hip : pose.knee;
        const Eigen::Vector3d got(run.column(name + "_flexion")[f], run.column(name + "_adduction")[f],
                                  run.column(name + "_rotation")[f]);
        worst = std::max(worst, (got - truth).cwiseAbs().maxCoeff());
        EXPECT_EQ(run.column(name + "_flag")[f], 0.0);
      }
      EXPECT_LT(worst, 1e-9) << name;  // landmarks exact to ~1e-16 m: angles to ~1e-13 deg
    }
}

TEST(JointAngles, SignsOfSimplePoses) {
  // Right leg, pelvis aligned with the lab (X forward, Y up, Z right): knee in front of the
  // hip is hip flexion; ankle behind the knee is knee flexion; knee moved towards the
  // midline (−Z for the right leg) is hip adduction.
  const auto plugin = kinelab::test::stock_plugin("metric_joint_angles");
  auto p = kinelab::test::make_points(kLandmarks, 1, 100.0);
  place_body(*p, 0, Eigen::Matrix3d::Identity(), {0, 1, 0}, Pose{{30, 10, 0}, {40, 0, 0}}, Pose{{-10, -5, 0}, {5, 0, 0}});
  EXPECT_GT(p->at(0, *p->landmark_index("right_knee")).x(), 0.0);                                   // knee forward
  EXPECT_LT(p->at(0, *p->landmark_index("right_knee")).z(), 0.09);                                  // knee medial
  EXPECT_LT(p->at(0, *p->landmark_index("right_ankle")).x(), p->at(0, *p->landmark_index("right_knee")).x() + 0.0);
  const auto hip = plugin.run({{"joint", "hip"}, {"side", "right"}, {"landmarks", role_map("right", true, true)}}, {{"points", p}});
  EXPECT_NEAR(hip.column("right_hip_flexion")[0], 30.0, 1e-9);
  EXPECT_NEAR(hip.column("right_hip_adduction")[0], 10.0, 1e-9);
  // Left hip abducted by 5: knee further left (more −Z) than the hip.
  EXPECT_LT(p->at(0, *p->landmark_index("left_knee")).z(), -0.09);
}

TEST(JointAngles, WithoutCondylesTheKneeAdductionIsZeroAndFlexionIsTheSegmentAngle) {
  const auto plugin = kinelab::test::stock_plugin("metric_joint_angles");
  const Scene s = random_scene(40, false, 9);
  const auto run = plugin.run({{"joint", "knee"}, {"side", "right"}}, {{"points", s.points}});
  const auto hip = *s.points->landmark_index("right_hip"), knee = *s.points->landmark_index("right_knee"),
             ankle = *s.points->landmark_index("right_ankle");
  for (int f = 0; f < 40; ++f) {
    EXPECT_NEAR(run.column("right_knee_adduction")[f], 0.0, 1e-9) << f;
    // Independent: flexion = 180° − the angle between knee->hip and knee->ankle.
    const Eigen::Vector3d a = s.points->at(f, hip) - s.points->at(f, knee), b = s.points->at(f, ankle) - s.points->at(f, knee);
    EXPECT_NEAR(run.column("right_knee_flexion")[f], 180.0 - std::atan2(a.cross(b).norm(), a.dot(b)) * kDeg, 1e-9) << f;
  }
  EXPECT_TRUE(run.logged(kinelab::LogLevel::warn, "knee ab/adduction is therefore 0 by construction"));
}

TEST(JointAngles, WithoutCondylesTheHipIsExactWhenTheKneeOnlyFlexes) {
  // The femur's z is then the normal of the hip-knee-ankle plane, which for a pure-flexion
  // knee is the femur's true z.
  const auto plugin = kinelab::test::stock_plugin("metric_joint_angles");
  const Scene s = random_scene(40, true, 13);
  const auto run = plugin.run({{"joint", "hip"}, {"side", "left"}}, {{"points", s.points}});
  for (int f = 0; f < 40; ++f) {
    const Eigen::Vector3d got(run.column("left_hip_flexion")[f], run.column("left_hip_adduction")[f],
                              run.column("left_hip_rotation")[f]);
    EXPECT_LT((got - s.left[static_cast<std::size_t>(f)].hip).cwiseAbs().maxCoeff(), 1e-9) << f;
  }
}

TEST(JointAngles, StraightKneeWithoutCondylesIsInterpolatedAndFlagged) {
  const auto plugin = kinelab::test::stock_plugin("metric_joint_angles");
  auto p = kinelab::test::make_points(kLandmarks, 5, 100.0);
  for (int f = 0; f < 5; ++f) {
    const double knee_flexion = f == 2 ? 0.0 : 10.0 + 5 * f;  // frame 2: straight, the leg plane is undefined
    place_body(*p, f, Eigen::Matrix3d::Identity(), {0, 1, 0}, Pose{{20, 0, 0}, {knee_flexion, 0, 0}}, Pose{{0, 0, 0}, {10, 0, 0}});
  }
  const auto run = plugin.run({{"joint", "hip"}, {"side", "right"}}, {{"points", p}});
  EXPECT_EQ(run.column("right_hip_flag")[2], 1.0);
  EXPECT_NEAR(run.column("right_hip_flexion")[2], 20.0, 1e-9);  // interpolated between two 20s
  EXPECT_EQ(run.column("right_hip_flag")[1], 0.0);
}

TEST(JointAngles, BadParameters) {
  const auto plugin = kinelab::test::stock_plugin("metric_joint_angles");
  auto expect_param = [&](std::map<std::string, Value> params, const kinelab::BodyModel* model, const std::string& text) {
    try {
      plugin.create(std::move(params), model);
      ADD_FAILURE() << "no ParamError: " << text;
    } catch (const kinelab::ParamError& e) {
      EXPECT_EQ(e.param(), "landmarks");
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  expect_param({{"joint", "knee"}, {"side", "right"}, {"landmarks", Value(Value::Map{{"heel", Value("x")}})}}, nullptr,
               "unknown role 'heel'");
  expect_param({{"joint", "knee"}, {"side", "right"}, {"landmarks", Value(Value::Map{{"knee_lateral", Value("x")}})}},
               nullptr, "give both knee_lateral and knee_medial");
  kinelab::BodyModel model;
  model.name = "m";
  model.landmarks = {"right_hip", "right_knee", "right_ankle"};
  expect_param({{"joint", "knee"}, {"side", "right"}}, &model, "landmark 'right_toe' is not in body model 'm'");
  // Data: a missing landmark is named.
  auto p = kinelab::test::make_points({"right_hip", "right_knee"}, 2, 100.0);
  try {
    plugin.run({{"joint", "knee"}, {"side", "right"}}, {{"points", p}});
    ADD_FAILURE();
  } catch (const kinelab::DataError& e) {
    EXPECT_NE(std::string(e.what()).find("'right_ankle', 'right_toe' not in the 3D points"), std::string::npos) << e.what();
  }
}

namespace {

// Minimal TRC reader for the test: marker names on line 4, data from line 7, tab separated,
// blank cells for missing markers, millimetres.
std::shared_ptr<kinelab::Points3D> read_trc(const std::filesystem::path& file, const std::vector<std::string>& wanted) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::string cell;
    std::stringstream ss(s);
    while (std::getline(ss, cell, '\t')) cells.push_back(cell);
    return cells;
  };
  const auto header = split(lines.at(3));
  std::map<std::string, std::size_t> column;  // marker -> first data column
  for (std::size_t c = 2; c < header.size(); ++c)
    if (!header[c].empty()) column[header[c]] = c;
  const auto rate = split(lines.at(2));
  auto p = kinelab::test::make_points(wanted, static_cast<Eigen::Index>(lines.size() - 6), std::stod(rate.at(0)));
  Eigen::Index f = 0;
  for (std::size_t l = 6; l < lines.size(); ++l) {
    if (lines[l].empty()) continue;
    const auto cells = split(lines[l]);
    for (const auto& name : wanted) {
      if (!column.count(name)) continue;  // not in the file: computed later by the test
      const std::size_t c = column.at(name);
      if (c + 2 >= cells.size() || cells[c].empty()) continue;
      kinelab::test::set_point(*p, name, f,
                               1e-3 * Eigen::Vector3d(std::stod(cells[c]), std::stod(cells[c + 1]), std::stod(cells[c + 2])));
    }
    ++f;
  }
  p->xyz_m.conservativeResize(f, Eigen::NoChange);
  return p;
}

// OpenSim .mot: header up to "endheader", then a line of column names and rows.
std::map<std::string, std::vector<double>> read_mot(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line) && line.rfind("endheader", 0) != 0) {
  }
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::stringstream ss(line);
    std::string n;
    while (ss >> n) names.push_back(n);
  }
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    for (const auto& n : names) {
      double v;
      if (!(ss >> v)) break;
      cols[n].push_back(v);
    }
  }
  return cols;
}

}  // namespace

// The file's joint-centre columns (RHJC, RKJC, RAJC) are empty; the hip centre is estimated
// from the pelvis markers by Harrington et al. (2007, J Biomech 40:595), in the ISB pelvis
// frame (origin mid-ASIS, z to the right, x anterior in the ASIS/mid-PSIS plane), mm:
//   x = −0.24 PD − 9.9,  y = −0.30 PW − 10.9,  z = +(0.33 PW + 7.3) (right side),
// PW = ASIS distance, PD = mid-ASIS to mid-PSIS distance.
void add_harrington_right_hip(kinelab::Points3D& p) {
  const auto col = [&](const char* n) { return *p.landmark_index(n); };
  const Eigen::Index hjc = col("RHJC_est"), rasi = col("RASI"), lasi = col("LASI"), rpsi = col("RPSI"), lpsi = col("LPSI");
  for (Eigen::Index f = 0; f < p.frames(); ++f) {
    if (!p.has(f, rasi) || !p.has(f, lasi) || !p.has(f, rpsi) || !p.has(f, lpsi)) continue;
    const Eigen::Vector3d mid_asis = 0.5 * (p.at(f, rasi) + p.at(f, lasi));
    const Eigen::Vector3d mid_psis = 0.5 * (p.at(f, rpsi) + p.at(f, lpsi));
    const Eigen::Vector3d z = (p.at(f, rasi) - p.at(f, lasi)).normalized();
    const Eigen::Vector3d forward = mid_asis - mid_psis;
    const Eigen::Vector3d x = (forward - forward.dot(z) * z).normalized();
    const Eigen::Vector3d y = z.cross(x);
    const double pw_mm = 1e3 * (p.at(f, rasi) - p.at(f, lasi)).norm(), pd_mm = 1e3 * forward.norm();
    const Eigen::Vector3d local_mm(-0.24 * pd_mm - 9.9, -0.30 * pw_mm - 10.9, 0.33 * pw_mm + 7.3);
    p.at(f, hjc) = mid_asis + 1e-3 * (local_mm.x() * x + local_mm.y() * y + local_mm.z() * z);
  }
}

TEST(JointAngles, RealRunningKneeFlexionFollowsOpenSim) {
  KINELAB_REQUIRE_SHARED_DATA(dir, "running");
  // A real overground run at 150 Hz (virtual femoral condyle and malleolus markers, pelvis
  // markers for the hip centre) against OpenSim's inverse kinematics (Rajagopal model) knee_angle_r.
  auto points = read_trc(dir / "motion_capture_run.trc", {"RASI", "LASI", "RPSI", "LPSI", "RLFCv", "RMFCv", "RLMALv",
                                                          "RMMALv", "RTOE", "RHJC_est"});
  add_harrington_right_hip(*points);
  const auto mot = read_mot(dir / "ik_output_run.mot");
  const auto plugin = kinelab::test::stock_plugin("metric_joint_angles");
  Value::Map roles{{"hip", Value("RHJC_est")},        {"toe", Value("RTOE")},
                   {"knee_lateral", Value("RLFCv")},   {"knee_medial", Value("RMFCv")},
                   {"ankle_lateral", Value("RLMALv")}, {"ankle_medial", Value("RMMALv")}};
  const auto run = plugin.run({{"joint", "knee"}, {"side", "right"}, {"landmarks", Value(roles)}}, {{"points", points}});
  const auto flexion = run.column("right_knee_flexion");
  const auto& time = mot.at("time");
  const auto& opensim = mot.at("knee_angle_r");
  double sum2 = 0.0, max_abs = 0.0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int n = 0;
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const auto f = static_cast<Eigen::Index>(std::lround(time[i] * points->fps));
    if (f >= flexion.size() || !std::isfinite(flexion[f])) continue;
    const double d = flexion[f] - opensim[i];
    sum2 += d * d;
    max_abs = std::max(max_abs, std::abs(d));
    sx += flexion[f], sy += opensim[i], sxx += flexion[f] * flexion[f], syy += opensim[i] * opensim[i],
        sxy += flexion[f] * opensim[i];
    lo = std::min(lo, flexion[f]);
    hi = std::max(hi, flexion[f]);
    ++n;
  }
  const double rms = std::sqrt(sum2 / n);
  const double mean = (sx - sy) / n;
  const double sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  const double r = (n * sxy - sx * sy) / std::sqrt((n * sxx - sx * sx) * (n * syy - sy * sy));
  std::printf("running knee flexion vs OpenSim IK: %d frames, range %.1f..%.1f deg, difference mean %.2f sd %.2f "
              "deg (RMS %.2f, max %.2f), r = %.5f\n",
              n, lo, hi, mean, sd, rms, max_abs, r);
  ASSERT_GT(n, 100);
  // Plausibility, not identity: OpenSim's knee is the scaled Rajagopal model's 1-DOF joint
  // fitted to all markers by least squares; here the femur runs from a regression hip centre
  // to the condyle midpoint (the femur length so defined varies 338..369 mm over the run: soft
  // tissue and the regression), so the zero differs (the simple 3D thigh–shank angle of the
  // same points is 9.3 deg below OpenSim too). The shape must match: correlation above 0.98,
  // the difference's spread under 5 deg, its offset under 15 deg, a running knee's range.
  EXPECT_GT(r, 0.98);
  EXPECT_LT(sd, 5.0);
  EXPECT_LT(std::abs(mean), 15.0);
  EXPECT_LT(lo, 15.0);
  EXPECT_GT(hi, 60.0);
  EXPECT_LT(hi, 130.0);
}
