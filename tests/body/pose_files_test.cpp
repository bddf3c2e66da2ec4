// Pose and schedule files: the format, its errors (message text), the bundled poses, and
// the `sitfly body` command.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "body/body.hpp"
#include "common/atomic_write.hpp"
#include "common/error.hpp"
#include "common/units.hpp"

namespace sitfly::body {
namespace {

const std::filesystem::path kPoseDir = std::filesystem::path(SITFLY_SOURCE_DIR) / "data/poses";

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(BodyPoseFile, SymmetricAndPerSideKeys) {
  const Pose p = parse_pose(R"(
name = "x"
description = "test"
[joints_deg]
knee_flexion = 90
right_knee_flexion = 45   # one side overrides the symmetric value
neck_flexion = -10
)",
                            "x.toml");
  EXPECT_EQ(p.name, "x");
  EXPECT_EQ(p.description, "test");
  EXPECT_DOUBLE_EQ(p[Joint::kLeftKneeFlexion], deg_to_rad(90.0));
  EXPECT_DOUBLE_EQ(p[Joint::kRightKneeFlexion], deg_to_rad(45.0));
  EXPECT_DOUBLE_EQ(p[Joint::kNeckFlexion], deg_to_rad(-10.0));
  EXPECT_EQ(p[Joint::kRightHipFlexion], 0.0);
}

TEST(BodyPoseFile, Errors) {
  EXPECT_EQ(error_of([] { parse_pose("[joints_deg]\nknee = 3\n", "p.toml"); }).substr(0, 48),
            "p.toml:2: joints_deg.knee: unknown joint 'knee' ");
  EXPECT_EQ(error_of([] { parse_pose("[joints_deg]\nknee_flexion = 200\n", "p.toml"); }),
            "p.toml:2: joints_deg.knee_flexion: 200 deg is outside [-180, 180]");
  EXPECT_EQ(error_of([] { parse_pose("[joints_deg]\nknee_flexion = \"a\"\n", "p.toml"); }),
            "p.toml:2: joints_deg.knee_flexion: must be a number (degrees)");
  EXPECT_EQ(error_of([] { parse_pose("colour = 1\n", "p.toml"); }),
            "p.toml:1: unknown key 'colour' (allowed: name, description, joints_deg)");
  EXPECT_EQ(error_of([] { parse_pose("name = \n", "p.toml"); }).substr(0, 24),
            "p.toml:1: invalid TOML: ");
  const std::string missing = error_of([] { find_pose("no-such-pose", kPoseDir); });
  EXPECT_NE(missing.find("no pose 'no-such-pose' (available: belly-to-earth, "), std::string::npos)
      << missing;
}

TEST(BodyPoseFile, NameMustMatchFileName) {
  const auto dir = std::filesystem::temp_directory_path() / "sitfly-body-test-poses";
  write_file_atomic(dir / "mine.toml", "name = \"other\"\n");
  EXPECT_EQ(error_of([&] { read_pose(dir / "mine.toml"); }),
            (dir / "mine.toml").string() + ": name 'other' differs from the file name 'mine'");
  std::filesystem::remove_all(dir);
}

TEST(BodyPoseFile, BundledPosesLoad) {
  const auto names = list_poses(kPoseDir);
  for (const char* required :
       {"standing", "belly-to-earth", "sitfly-a", "sitfly-b", "sitfly-c", "sitfly-paper"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
    const Pose p = find_pose(required, kPoseDir);
    EXPECT_EQ(p.name, required);
    EXPECT_FALSE(p.description.empty());
  }
  EXPECT_EQ(find_pose("standing", kPoseDir).angles_rad, JointVector::Zero());
  const Pose a = find_pose("sitfly-a", kPoseDir);
  EXPECT_DOUBLE_EQ(a[Joint::kRightHipFlexion], deg_to_rad(90.0));
  EXPECT_DOUBLE_EQ(find_pose("sitfly-b", kPoseDir)[Joint::kLeftKneeFlexion], deg_to_rad(45.0));
}

TEST(BodyJointNames, RoundTrip) {
  for (int i = 0; i < kJointCount; ++i) {
    const auto j = static_cast<Joint>(i);
    EXPECT_EQ(joint_from_name(name(j)), j);
  }
  EXPECT_EQ(name(Joint::kLeftAnklePlantarflexion), "left_ankle_plantarflexion");
  EXPECT_FALSE(joint_from_name("elbow").has_value());
}

TEST(BodyScheduleFile, ParsesKeyframesWithOverrides) {
  const PoseSchedule s = parse_pose_schedule(R"(
name = "sit-to-box"
interpolation = "smoothstep"
[[keyframe]]
time_s = 0.0
pose = "sitfly-a"
[[keyframe]]
time_s = 2.5
pose = "belly-to-earth"
joints_deg = { knee_flexion = 80 }
[[keyframe]]
time_s = 3
)",
                                             "s.toml", kPoseDir);
  ASSERT_EQ(s.keyframes.size(), 3U);
  EXPECT_EQ(s.interpolation, PoseSchedule::Interpolation::kSmoothstep);
  EXPECT_EQ(s.keyframes[0].pose.name, "sitfly-a");
  EXPECT_DOUBLE_EQ(s.keyframes[1].time_s, 2.5);
  EXPECT_DOUBLE_EQ(s.keyframes[1].pose[Joint::kRightKneeFlexion], deg_to_rad(80.0));
  EXPECT_DOUBLE_EQ(s.keyframes[1].pose[Joint::kRightShoulderAbduction], deg_to_rad(90.0));
  EXPECT_EQ(s.keyframes[2].pose.angles_rad, JointVector::Zero());  // no pose: standing
}

TEST(BodyScheduleFile, Errors) {
  EXPECT_EQ(error_of([] { parse_pose_schedule("name = \"a\"\n", "s.toml", kPoseDir); }),
            "s.toml: needs at least one [[keyframe]]");
  EXPECT_EQ(error_of([] {
              parse_pose_schedule("[[keyframe]]\ntime_s = 1\n[[keyframe]]\ntime_s = 1\n", "s.toml",
                                  kPoseDir);
            }),
            "s.toml:4: keyframe[1].time_s 1 must be greater than the previous 1");
  EXPECT_EQ(error_of([] {
              parse_pose_schedule("[[keyframe]]\npose = \"standing\"\n", "s.toml", kPoseDir);
            }),
            "s.toml:1: keyframe[0].time_s is required and must be a number");
  EXPECT_EQ(error_of([] {
              parse_pose_schedule("interpolation = \"cubic\"\n[[keyframe]]\ntime_s = 0\n", "s.toml",
                                  kPoseDir);
            }),
            "s.toml:1: interpolation 'cubic' must be 'linear' or 'smoothstep'");
  EXPECT_EQ(error_of([] {
              parse_pose_schedule("[[keyframe]]\ntime_s = 0\nspeed = 2\n", "s.toml", kPoseDir);
            }),
            "s.toml:3: unknown key 'keyframe[0].speed' (allowed: time_s, pose, joints_deg)");
}

TEST(BodyPoseDirectory, EnvironmentWins) {
  ::setenv("SITFLY_DATA_DIR", "/some/where", 1);
  EXPECT_EQ(default_pose_directory(), std::filesystem::path("/some/where/poses"));
  ::unsetenv("SITFLY_DATA_DIR");
  // From a binary inside the source tree, walking up finds data/poses.
  EXPECT_EQ(std::filesystem::weakly_canonical(default_pose_directory(
                std::filesystem::path(SITFLY_SOURCE_DIR) / "src/cli/sitfly")),
            std::filesystem::weakly_canonical(kPoseDir));
}

std::string run_capture(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    return out;
  }
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) {
    out.append(buffer, n);
  }
  ::pclose(pipe);
  return out;
}

TEST(BodyCommand, JsonKeysAndValues) {
  const char* exe = std::getenv("SITFLY_EXE");
  if (exe == nullptr) {
    GTEST_SKIP() << "SITFLY_EXE is set by ctest";
  }
  const std::string out = run_capture(
      std::string(exe) + " body --pose sitfly-a --mass 70 --height 1.7 --json --pose-dir " +
      kPoseDir.string());
  const Json j = Json::parse(out);
  for (const char* key : {"mass_kg", "com_m", "inertia_about_com_kgm2", "inertia_about_ref_kgm2",
                          "static_moments_kgm", "principal_moments_kgm2", "principal_axes"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_DOUBLE_EQ(j["mass_kg"].get<double>(), 70.0);
  const MassProperties mp =
      mass_properties(make_jumper(70.0, 1.7), find_pose("sitfly-a", kPoseDir));
  EXPECT_DOUBLE_EQ(j["inertia_about_com_kgm2"][1][1].get<double>(),
                   mp.inertia_about_com_kgm2(1, 1));
  EXPECT_DOUBLE_EQ(j["com_m"][2].get<double>(), mp.com_m.z());
  // A bad table is one line naming the option.
  const std::string err = run_capture(std::string(exe) + " body --table foo 2>&1");
  EXPECT_EQ(err, "sitfly body: --table 'foo' must be 'paper' or 'de-leva'\n");
}

}  // namespace
}  // namespace sitfly::body
