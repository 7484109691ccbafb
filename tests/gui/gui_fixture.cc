#include "tests/gui/gui_fixture.h"

#include "core/geometry/protocol_rig.h"
#include "core/io/video_source.h"
#include "widgets/document/document.h"

#include <QApplication>
#include <QTimer>
#include <QWidget>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <memory>

namespace swarmtrack {

GuiFixture MakeHelixFixture(int num_tracks, int frames, bool with_images) {
  GuiFixture fixture;
  fixture.rig = MakeProtocolRig();
  // Barrel distortion, so epipolar curves are really curved.
  fixture.rig.left.dist << -0.25, 0.05, 0, 0, 0;
  fixture.rig.right.dist << -0.2, 0.04, 0, 0, 0;
  fixture.rig.UpdateFundamental();
  fixture.left.frames.assign(frames, {});
  fixture.right.frames.assign(frames, {});
  for (int i = 0; i < num_tracks; ++i) {
    Track track;
    track.id = i;
    track.label = i % 3 == 0 ? "fly " + std::to_string(i) : "";
    const double cx = 0.25 + 0.5 * std::fmod(i * 0.618034, 1.0);
    const double cy = 0.25 + 0.5 * std::fmod(i * 0.414214, 1.0);
    const double radius = 0.04 + 0.03 * std::fmod(i * 0.3, 1.0);
    const double phase = i * 0.7;
    for (int f = i % 7; f <= frames - 1 - i % 5; ++f) {
      TrackPoint point;
      point.frame = f;
      const double angle = phase + 0.15 * f;
      point.position = Eigen::Vector3d(cx + radius * std::cos(angle), cy + radius * std::sin(angle),
                                       0.2 + 0.6 * f / std::max(1, frames - 1));
      point.left = fixture.rig.left.Project(point.position);
      point.right = fixture.rig.right.Project(point.position);
      point.left_index = static_cast<int>(fixture.left.frames[f].size());
      point.right_index = static_cast<int>(fixture.right.frames[f].size());
      fixture.left.frames[f].push_back({point.left.x(), point.left.y(), 20, 0.8, false});
      fixture.right.frames[f].push_back({point.right.x(), point.right.y(), 20, 0.8, false});
      if (i == 1 && f == 3) point.flags = kFlagManual;
      track.points.push_back(point);
    }
    fixture.tracks.Add(std::move(track));
  }
  if (with_images) {
    for (int f = 0; f < frames; ++f) {
      for (int view = 0; view < 2; ++view) {
        const Camera& camera = fixture.rig.camera(view);
        cv::Mat image(camera.height, camera.width, CV_8U, cv::Scalar(200));
        for (const Detection& d : (view == 0 ? fixture.left : fixture.right).frames[f]) {
          cv::circle(
              image,
              cv::Point(static_cast<int>(std::lround(d.x)), static_cast<int>(std::lround(d.y))), 3,
              cv::Scalar(40), cv::FILLED);
        }
        (view == 0 ? fixture.left_images : fixture.right_images).push_back(image);
      }
    }
  }
  return fixture;
}

void LoadFixture(const GuiFixture& fixture, Document* document) {
  document->setRig(fixture.rig, "fixture-rig.yml");
  if (!fixture.left_images.empty()) {
    document->setFrameSources(std::make_shared<MemoryFrameSource>("left", fixture.left_images),
                              std::make_shared<MemoryFrameSource>("right", fixture.right_images));
  }
  document->loadDetections(View::kLeft, fixture.left);
  document->loadDetections(View::kRight, fixture.right);
  document->loadTracks(fixture.tracks);
}

void AnswerNextModal(const std::function<void(QWidget*)>& answer) {
  auto* timer = new QTimer;
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [timer, answer] {
    if (QWidget* modal = QApplication::activeModalWidget()) {
      timer->stop();
      timer->deleteLater();
      answer(modal);
    }
  });
  timer->start();
}

}  // namespace swarmtrack
