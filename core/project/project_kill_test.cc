// A process that saves a project and its tracks over and over is killed at
// random moments: afterwards each file is complete, either its old or its
// new content, and the project still opens.
#include "core/project/project.h"
#include "core/tracks/tracks_csv.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <random>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace swarmtrack {
namespace {

namespace fs = std::filesystem;

TrackSet MakeTracks(int count, int length, double shift) {
  TrackSet tracks;
  for (int id = 0; id < count; ++id) {
    Track track;
    track.id = id;
    for (int frame = 0; frame < length; ++frame) {
      TrackPoint point;
      point.frame = frame;
      point.position = Eigen::Vector3d(0.001 * id + shift, 0.002 * frame, 0.5 + 1e-4 * id * frame);
      point.left = Eigen::Vector2d(10.0 + id, 20.0 + frame);
      point.right = Eigen::Vector2d(11.0 + id, 21.0 + frame + shift);
      track.points.push_back(point);
    }
    tracks.Add(track);
  }
  return tracks;
}

TEST(ProjectKillTest, KilledSavesLeaveCompleteFiles) {
  const fs::path dir =
      fs::temp_directory_path() / ("swarmtrack_project_kill_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string project_path = (dir / "p.swarmproj").string();
  const std::string tracks_path = (dir / "p.tracks.csv").string();
  const TrackSet versions[2] = {MakeTracks(60, 200, 0.0), MakeTracks(60, 200, 0.25)};
  Project projects[2];
  for (int v = 0; v < 2; ++v) {
    projects[v].tracks = tracks_path;
    projects[v].current_frame = 10 + v;
  }
  const auto save = [&](int v) {
    WriteTracksCsv(tracks_path, versions[v]);
    WriteProject(project_path, projects[v]);
  };
  // Kills fall within the first three saves, however fast this build is.
  const auto start = std::chrono::steady_clock::now();
  save(0);
  const auto save_us = std::chrono::duration_cast<std::chrono::microseconds>(
                           std::chrono::steady_clock::now() - start)
                           .count();

  std::mt19937 random(5);
  std::uniform_int_distribution<int> delay_us(0, static_cast<int>(3 * save_us) + 1000);
  int saw_new_tracks = 0;
  for (int round = 0; round < 12; ++round) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int k = 1;; ++k) save(k % 2);
    }
    usleep(static_cast<useconds_t>(delay_us(random)));
    kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status));

    const Project project = ReadProject(project_path);
    EXPECT_TRUE(project.current_frame == 10 || project.current_frame == 11) << round;
    const ProjectData data = LoadProjectData(project);
    ASSERT_TRUE(data.tracks.has_value());
    const bool old_or_new = *data.tracks == versions[0] || *data.tracks == versions[1];
    ASSERT_TRUE(old_or_new) << "round " << round;
    saw_new_tracks += *data.tracks == versions[1];
  }
  // The kills landed at different moments of the saves.
  EXPECT_GT(saw_new_tracks, 0);
  EXPECT_LT(saw_new_tracks, 12);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarmtrack
