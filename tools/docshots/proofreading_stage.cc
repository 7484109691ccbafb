#include "tools/docshots/proofreading_stage.h"

#include "app/edit_actions.h"
#include "app/main_window.h"
#include "core/tracks/track_edits.h"
#include "widgets/document/document.h"
#include "widgets/image_views/image_view.h"
#include "widgets/image_views/point_edit_tool.h"
#include "widgets/image_views/stereo_view_panel.h"

#include <QAction>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDockWidget>
#include <QSplitter>
#include <QTimer>
#include <QUndoStack>

#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

namespace swarmtrack {
namespace {

constexpr int kContext = 12;  // frames both tracks must exist on each side of the approach

QCommandLineOption StageOption() {
  return QCommandLineOption(
      "stage",
      "With --open-demo, stage a proofreading screenshot: swap-before, swap-after or add-point.",
      "name");
}

struct Approach {
  TrackId a = -1;
  TrackId b = -1;
  FrameIndex frame = 0;
  double distance = std::numeric_limits<double>::infinity();
};

// The two tracks that come closest in 3D (yet stay two visible markers in
// the left image), where an identity switch is most likely.
Approach ClosestApproach(const TrackSet& tracks) {
  Approach best;
  const FrameIndex last = tracks.MaxFrame();
  struct Mark {
    TrackId id;
    Eigen::Vector2d pixel;
    Eigen::Vector3d position;
  };
  std::vector<Mark> marks;
  for (FrameIndex f = kContext; f + kContext <= last; ++f) {
    marks.clear();
    for (const Track& track : tracks.tracks()) {
      const TrackPoint* point = track.At(f);
      if (point && point->HasLeft() && point->HasPosition() && track.At(f - kContext) &&
          track.At(f + kContext)) {
        marks.push_back({track.id, point->left, point->position});
      }
    }
    for (size_t i = 0; i < marks.size(); ++i) {
      for (size_t j = i + 1; j < marks.size(); ++j) {
        const double d = (marks[i].position - marks[j].position).norm();
        if (d < best.distance && (marks[i].pixel - marks[j].pixel).norm() >= 6) {
          best = {marks[i].id, marks[j].id, f, d};
        }
      }
    }
  }
  return best;
}

// The image views take most of the width; the track table steps aside.
void WidenImageViews(MainWindow* window) {
  for (QDockWidget* dock : window->findChildren<QDockWidget*>()) {
    if (window->dockWidgetArea(dock) == Qt::RightDockWidgetArea) dock->hide();
  }
  if (auto* splitter = window->findChild<QSplitter*>("CentralSplitter")) {
    splitter->setSizes({1150, 450});
  }
}

void StageSwap(MainWindow* window, bool fixed) {
  Document* document = window->document();
  const Approach approach = ClosestApproach(document->tracks());
  if (approach.a < 0) return;
  // The tracker's mistake, made as an edit so that the history shows it.
  const FrameIndex from = approach.frame + 1;
  document->editTracks(
      [&] { return SwapTracks(document->tracks(), approach.a, approach.b, from); },
      QCoreApplication::translate("swarmtrack::ProofreadingStage",
                                  "Identity switch of tracks %1 and %2 at frame %3 (staged)")
          .arg(approach.a)
          .arg(approach.b)
          .arg(from));
  document->setSelection({approach.a, approach.b});
  document->setCurrentFrame(from);
  if (fixed) window->findChild<QAction*>("SwapTracksAction")->trigger();
  WidenImageViews(window);
  window->stereoViews()->setTrailLength(25);
  document->setCurrentFrame(from + 6);
  // Centred where the two tracks met, in each view.
  for (View view : {View::kLeft, View::kRight}) {
    const TrackPoint* a = document->tracks().Find(approach.a)->At(approach.frame);
    const TrackPoint* b = document->tracks().Find(approach.b)->At(approach.frame);
    const Eigen::Vector2d center =
        view == View::kLeft ? 0.5 * (a->left + b->left) : 0.5 * (a->right + b->right);
    window->stereoViews()->imageView(view)->matchView(3.0, QPointF(center.x(), center.y()));
  }
}

void StageAddPoint(MainWindow* window) {
  Document* document = window->document();
  const FrameIndex frame = document->currentFrame();
  // A track whose point at this frame came from a detection in both views.
  const Track* chosen = nullptr;
  for (const Track& track : document->tracks().tracks()) {
    const TrackPoint* point = track.At(frame);
    if (point && point->left_index >= 0 && point->right_index >= 0 && track.id % 7 == 3) {
      chosen = &track;
      break;
    }
  }
  if (!chosen) return;
  const TrackId id = chosen->id;
  const TrackPoint point = *chosen->At(frame);
  document->editTracks([&] { return DeletePoints(document->tracks(), id, frame, frame); },
                       QCoreApplication::translate("swarmtrack::ProofreadingStage",
                                                   "Delete frame %1 of track %2 (staged)")
                           .arg(frame)
                           .arg(id));
  document->setSelection({id});
  WidenImageViews(window);
  window->findChild<QAction*>("AddPointAction")->trigger();
  window->editActions()->pointTool()->clickToAdd(View::kLeft,
                                                 QPointF(point.left.x(), point.left.y()), true);
  window->stereoViews()
      ->imageView(View::kLeft)
      ->matchView(2.5, QPointF(point.left.x(), point.left.y()));
  window->stereoViews()
      ->imageView(View::kRight)
      ->matchView(1.5, QPointF(point.right.x(), point.right.y()));
}

}  // namespace

void AddProofreadingOptions(QCommandLineParser* parser) { parser->addOption(StageOption()); }

bool ApplyProofreadingOptions(const QCommandLineParser& parser, MainWindow* window) {
  if (!parser.isSet("stage")) return true;
  const QString stage = parser.value("stage");
  if (stage != "swap-before" && stage != "swap-after" && stage != "add-point") {
    std::cerr << "swarmtrack: --stage expects swap-before, swap-after or add-point, got '"
              << stage.toStdString() << "'\n";
    return false;
  }
  QObject::connect(window, &MainWindow::demoOpened, window, [window, stage](bool ok) {
    if (!ok) return;
    // After the other handlers (which set the start frame).
    QTimer::singleShot(0, window, [window, stage] {
      if (stage == "add-point") {
        StageAddPoint(window);
      } else {
        StageSwap(window, stage == "swap-after");
      }
    });
  });
  return true;
}

}  // namespace swarmtrack
