#include "tools/docshots/proofreading_stage.h"

#include "app/edit_actions.h"
#include "app/main_window.h"
#include "core/tracks/track_edits.h"
#include "widgets/document/document.h"
#include "widgets/image_views/image_view.h"
#include "widgets/image_views/point_edit_tool.h"
#include "widgets/image_views/stereo_view_panel.h"
#include "widgets/panels/track_table_model.h"
#include "widgets/panels/track_table_panel.h"

#include <QAction>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDockWidget>
#include <QSplitter>
#include <QStringList>
#include <QTableView>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <utility>
#include <vector>

namespace swarmtrack {
namespace {

constexpr int kContext = 12;  // frames both tracks must exist on each side of the approach

QCommandLineOption StageOption() {
  return QCommandLineOption(
      "stage",
      "With --open-demo, stage a proofreading screenshot: swap-before, swap-after, add-point or "
      "selected-3d (a selected track, the others dimmed in 3D, some tracks verified).",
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

// A selected track among the others, dimmed, in the 3D view; the tracks
// nearest to it in the left image verified (one only up to this frame), so the
// table's check column, the ticks in the zoomed images and the rings in 3D show.
void StageSelected3d(MainWindow* window) {
  Document* document = window->document();
  const FrameIndex frame = document->currentFrame();
  const Track* longest = nullptr;
  for (const Track& track : document->tracks().tracks()) {
    const TrackPoint* point = track.At(frame);
    if (!point || !point->HasLeft() || track.FirstFrame() >= frame) continue;
    if (!longest || track.size() > longest->size()) longest = &track;
  }
  if (!longest) return;
  const TrackId selected = longest->id;
  const Eigen::Vector2d at = longest->At(frame)->left;
  std::vector<std::pair<double, TrackId>> near;
  for (const Track& track : document->tracks().tracks()) {
    const TrackPoint* point = track.At(frame);
    if (track.id == selected || !point || !point->HasLeft() || track.FirstFrame() >= frame) {
      continue;
    }
    near.emplace_back((point->left - at).norm(), track.id);
  }
  std::sort(near.begin(), near.end());
  std::vector<TrackId> verified{selected};
  for (size_t i = 0; i < near.size() && verified.size() < 6; i += 2) {
    verified.push_back(near[i].second);
  }
  QStringList ids;
  for (TrackId id : verified) ids << QString::number(id);
  const QString text =
      QCoreApplication::translate("swarmtrack::ProofreadingStage", "Verify tracks %1 (staged)")
          .arg(ids.join(", "));
  document->editTracks(
      [&] {
        TrackEdit edit = SetVerified(document->tracks(), verified[0], true);
        for (size_t i = 1; i < verified.size(); ++i) {
          edit = ComposeEdits(edit, SetVerified(document->tracks(), verified[i], true));
        }
        return edit;
      },
      text);
  // One more track checked only up to the frame before: the partial mark.
  if (near.size() > 1) {
    const TrackId partial = near[1].second;
    const FrameIndex first = document->tracks().Find(partial)->FirstFrame();
    document->editTracks(
        [&] { return SetVerified(document->tracks(), partial, true, first, frame - 1); },
        QCoreApplication::translate("swarmtrack::ProofreadingStage",
                                    "Verify track %1 up to frame %2 (staged)")
            .arg(partial)
            .arg(frame - 1));
  }
  document->setSelection({selected});
  // Verified first, as a click on the check column's header sorts them.
  window->trackTable()->tableView()->sortByColumn(TrackTableModel::kVerified, Qt::DescendingOrder);
  if (auto* splitter = window->findChild<QSplitter*>("CentralSplitter")) {
    splitter->setSizes({820, 780});
  }
  window->stereoViews()->imageView(View::kLeft)->matchView(2.5, QPointF(at.x(), at.y()));
  const Eigen::Vector2d right = longest->At(frame)->right;
  window->stereoViews()->imageView(View::kRight)->matchView(2.5, QPointF(right.x(), right.y()));
}

}  // namespace

void AddProofreadingOptions(QCommandLineParser* parser) { parser->addOption(StageOption()); }

bool ApplyProofreadingOptions(const QCommandLineParser& parser, MainWindow* window) {
  if (!parser.isSet("stage")) return true;
  const QString stage = parser.value("stage");
  if (stage != "swap-before" && stage != "swap-after" && stage != "add-point" &&
      stage != "selected-3d") {
    std::cerr << "swarmtrack: --stage expects swap-before, swap-after, add-point or "
                 "selected-3d, got '"
              << stage.toStdString() << "'\n";
    return false;
  }
  QObject::connect(window, &MainWindow::demoOpened, window, [window, stage](bool ok) {
    if (!ok) return;
    // After the other handlers (which set the start frame).
    QTimer::singleShot(0, window, [window, stage] {
      if (stage == "add-point") {
        StageAddPoint(window);
      } else if (stage == "selected-3d") {
        StageSelected3d(window);
      } else {
        StageSwap(window, stage == "swap-after");
      }
    });
  });
  return true;
}

}  // namespace swarmtrack
