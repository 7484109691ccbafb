#include "app/edit_actions.h"

#include "core/base/error.h"
#include "widgets/document/document.h"
#include "widgets/image_views/point_edit_tool.h"
#include "widgets/image_views/stereo_view_panel.h"

#include <QAction>
#include <QActionGroup>
#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFormLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QRegularExpression>
#include <QScreen>
#include <QScrollBar>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#include <algorithm>
#include <iterator>
#include <limits>
#include <tuple>

namespace swarmtrack {
namespace {

constexpr int kStatusMilliseconds = 6000;

QMenu* MenuNamed(QMainWindow* window, const char* name) {
  return window->menuBar()->findChild<QMenu*>(name, Qt::FindDirectChildrenOnly);
}

// "Track &Start" -> "Track Start": menu text as a person reads it.
QString PlainText(QString text) {
  text.remove(QRegularExpression("&(?!&)"));
  text.replace("&&", "&");
  if (text.endsWith("...")) text.chop(3);
  return text;
}

// The menu path of an action ("Tracks > Go To"), from the menus that show
// it; empty for actions that live only in the window.
QString MenuPath(const QAction* action) {
  const auto menu_of = [](const QAction* a) -> QMenu* {
    for (QObject* object : a->associatedObjects()) {
      if (auto* menu = qobject_cast<QMenu*>(object)) return menu;
    }
    return nullptr;
  };
  QStringList parts;
  for (QMenu* menu = menu_of(action); menu; menu = menu_of(menu->menuAction())) {
    parts.prepend(PlainText(menu->title()));
  }
  return parts.join(QStringLiteral(" > "));
}

}  // namespace

EditActions::EditActions(QMainWindow* window, Document* document, StereoViewPanel* views)
    : QObject(window), window_(window), document_(document), views_(views) {
  setObjectName("EditActions");
  point_tool_ = new PointEditTool(document_, views_, this);
  connect(point_tool_, &PointEditTool::message, this, [this](const QString& text) {
    if (text.isEmpty()) {
      window_->statusBar()->clearMessage();
    } else {
      window_->statusBar()->showMessage(text, point_tool_->isAdding() ? 0 : kStatusMilliseconds);
    }
  });
  createEditMenu();
  createTracksMenu();
  createHelpEntries();
  for (auto signal :
       {&Document::selectionChanged, &Document::tracksChanged, &Document::rigChanged}) {
    connect(document_, signal, this, &EditActions::updateActions);
  }
  connect(document_, &Document::tracksEdited, this, &EditActions::updateActions);
  connect(document_, &Document::currentFrameChanged, this, &EditActions::updateActions);
  window_->installEventFilter(this);
  updateActions();
}

QAction* EditActions::addAction(QMenu* menu, const QString& text, const char* name,
                                const QKeySequence& key, const char* icon) {
  auto* action = new QAction(text, window_);
  action->setObjectName(name);
  if (!key.isEmpty()) action->setShortcut(key);
  if (icon) action->setIcon(QIcon(QStringLiteral(":/icons/%1.svg").arg(icon)));
  // Shortcuts work wherever the focus is in the window, menus open or not.
  window_->addAction(action);
  if (menu) menu->addAction(action);
  return action;
}

void EditActions::createEditMenu() {
  QMenu* edit = MenuNamed(window_, "EditMenu");
  ST_CHECK(edit != nullptr, "EditActions needs the window's EditMenu");
  QUndoStack* stack = document_->undoStack();
  QAction* undo = stack->createUndoAction(window_, tr("&Undo"));
  undo->setObjectName("UndoAction");
  undo->setShortcut(QKeySequence::Undo);
  undo->setIcon(QIcon(":/icons/undo.svg"));
  QAction* redo = stack->createRedoAction(window_, tr("&Redo"));
  redo->setObjectName("RedoAction");
  redo->setShortcuts(
      {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  redo->setIcon(QIcon(":/icons/redo.svg"));

  undo_view_ = new QUndoView(stack);
  undo_view_->setObjectName("UndoView");
  undo_view_->setEmptyLabel(tr("<opened>"));
  history_dock_ = new QDockWidget(tr("Undo History"), window_);
  history_dock_->setObjectName("UndoHistoryDock");
  history_dock_->setWidget(undo_view_);
  window_->addDockWidget(Qt::RightDockWidgetArea, history_dock_);
  history_dock_->hide();
  QAction* history = history_dock_->toggleViewAction();
  history->setObjectName("UndoHistoryAction");
  history->setText(tr("Undo &History"));

  QAction* first = edit->actions().value(0, nullptr);
  edit->insertAction(first, undo);
  edit->insertAction(first, redo);
  edit->insertAction(first, history);
  edit->insertSeparator(first);
}

void EditActions::createTracksMenu() {
  QMenu* tools = MenuNamed(window_, "ToolsMenu");
  tracks_menu_ = new QMenu(tr("T&racks"), window_->menuBar());
  tracks_menu_->setObjectName("TracksMenu");
  window_->menuBar()->insertMenu(tools ? tools->menuAction() : nullptr, tracks_menu_);
  QMenu* menu = tracks_menu_;

  split_ = addAction(menu, tr("&Split at Current Frame"), "SplitTrackAction",
                     QKeySequence(Qt::Key_S), "split");
  split_->setStatusTip(tr("Cut the selected track before the current frame into two tracks"));
  connect(split_, &QAction::triggered, this, &EditActions::splitSelected);

  merge_ = addAction(menu, tr("&Merge..."), "MergeTracksAction", QKeySequence(Qt::Key_M), "merge");
  merge_->setStatusTip(tr("Join the two selected tracks into one"));
  connect(merge_, &QAction::triggered, this, &EditActions::mergeDialog);

  swap_ = addAction(menu, tr("S&wap Identities from Current Frame"), "SwapTracksAction",
                    QKeySequence(Qt::Key_W), "swap");
  swap_->setStatusTip(
      tr("Exchange the two selected tracks from the current frame on (fixes an identity switch)"));
  connect(swap_, &QAction::triggered, this, &EditActions::swapSelected);

  menu->addSeparator();
  relabel_ = addAction(menu, tr("&Relabel..."), "RelabelTrackAction", QKeySequence(Qt::Key_F2));
  relabel_->setStatusTip(tr("Give the selected track a new id or a label"));
  connect(relabel_, &QAction::triggered, this, &EditActions::relabelDialog);

  verify_ =
      addAction(menu, tr("Mark &Verified"), "VerifyTrackAction", QKeySequence(Qt::Key_V), "verify");
  verify_->setCheckable(true);
  verify_->setStatusTip(
      tr("Mark the selected tracks as checked by a person (again: unverified); re-runs keep "
         "verified tracks"));
  connect(verify_, &QAction::triggered, this,
          [this](bool checked) { setSelectedVerified(checked); });

  interpolate_ =
      addAction(menu, tr("&Interpolate Gap"), "InterpolateGapAction", QKeySequence(Qt::Key_I));
  interpolate_->setStatusTip(
      tr("Fill the selected track's gap around the current frame with the chosen method"));
  connect(interpolate_, &QAction::triggered, this,
          [this] { interpolateSelectedGap(interpolationMethod()); });
  QMenu* methods = menu->addMenu(tr("Interpolation Me&thod"));
  methods->setObjectName("InterpolationMethodMenu");
  method_group_ = new QActionGroup(this);
  for (auto [text, name, method] :
       {std::tuple{tr("&Linear"), "InterpolateLinearAction", InterpolationMethod::kLinear},
        std::tuple{tr("&Cubic (Catmull-Rom)"), "InterpolateCubicAction",
                   InterpolationMethod::kCatmullRom},
        std::tuple{tr("&Natural Cubic Spline"), "InterpolateSplineAction",
                   InterpolationMethod::kNaturalCubic}}) {
    QAction* action = methods->addAction(text);
    action->setObjectName(name);
    action->setCheckable(true);
    action->setData(static_cast<int>(method));
    action->setChecked(method == InterpolationMethod::kLinear);
    method_group_->addAction(action);
  }

  menu->addSeparator();
  delete_ = addAction(menu, tr("&Delete Track"), "DeleteTrackAction", QKeySequence(Qt::Key_Delete));
  connect(delete_, &QAction::triggered, this, &EditActions::deleteSelected);
  delete_points_ = addAction(menu, tr("Delete &Points in Range..."), "DeletePointsAction",
                             QKeySequence(Qt::SHIFT | Qt::Key_Delete));
  connect(delete_points_, &QAction::triggered, this, &EditActions::deletePointsDialog);

  menu->addSeparator();
  add_point_ = addAction(menu, tr("&Add Point"), "AddPointAction", QKeySequence(Qt::Key_A));
  add_point_->setCheckable(true);
  add_point_->setStatusTip(
      tr("Click the object in the left view, then on its epipolar curve in the right view"));
  connect(add_point_, &QAction::triggered, point_tool_, &PointEditTool::setAdding);
  connect(point_tool_, &PointEditTool::addingChanged, add_point_, &QAction::setChecked);

  ground_truth_ =
      addAction(menu, tr("&Ground-Truth Mode"), "GroundTruthModeAction", QKeySequence(Qt::Key_G));
  ground_truth_->setCheckable(true);
  ground_truth_->setStatusTip(
      tr("Click left, then right: the point is added and the frame advances"));
  connect(ground_truth_, &QAction::toggled, point_tool_, &PointEditTool::setGroundTruthMode);
  connect(point_tool_, &PointEditTool::groundTruthModeChanged, ground_truth_, &QAction::setChecked);

  new_track_ =
      addAction(menu, tr("&New Track"), "NewTrackAction", QKeySequence(Qt::CTRL | Qt::Key_T));
  new_track_->setStatusTip(tr("The next point you add starts a new track"));
  connect(new_track_, &QAction::triggered, point_tool_, &PointEditTool::startNewTrack);

  QMenu* go = menu->addMenu(tr("Go T&o"));
  go->setObjectName("TrackNavigationMenu");
  QAction* next_frame =
      addAction(go, tr("Next Frame"), "GroundTruthNextFrameAction", QKeySequence(Qt::Key_F));
  connect(next_frame, &QAction::triggered, this,
          [this] { document_->setCurrentFrame(document_->currentFrame() + 1); });
  QAction* previous_frame = addAction(go, tr("Previous Frame"), "GroundTruthPreviousFrameAction",
                                      QKeySequence(Qt::Key_B));
  connect(previous_frame, &QAction::triggered, this,
          [this] { document_->setCurrentFrame(document_->currentFrame() - 1); });
  QAction* next_track =
      addAction(go, tr("Next Track"), "NextTrackAction", QKeySequence(Qt::Key_Period));
  connect(next_track, &QAction::triggered, this, [this] { stepTrack(1); });
  QAction* previous_track =
      addAction(go, tr("Previous Track"), "PreviousTrackAction", QKeySequence(Qt::Key_Comma));
  connect(previous_track, &QAction::triggered, this, [this] { stepTrack(-1); });
  track_start_ = addAction(go, tr("Start of Selected Track"), "TrackStartAction",
                           QKeySequence(Qt::Key_BracketLeft));
  connect(track_start_, &QAction::triggered, this, [this] { jumpToTrackEnd(false); });
  track_end_ = addAction(go, tr("End of Selected Track"), "TrackEndAction",
                         QKeySequence(Qt::Key_BracketRight));
  connect(track_end_, &QAction::triggered, this, [this] { jumpToTrackEnd(true); });
}

void EditActions::createHelpEntries() {
  QMenu* help = MenuNamed(window_, "HelpMenu");
  if (!help) return;
  auto* shortcuts = new QAction(tr("&Keyboard Shortcuts"), window_);
  shortcuts->setObjectName("KeyboardShortcutsAction");
  shortcuts->setShortcuts({QKeySequence(Qt::Key_F1), QKeySequence(Qt::CTRL | Qt::Key_Slash)});
  window_->addAction(shortcuts);
  help->insertAction(help->actions().value(0, nullptr), shortcuts);
  help->insertSeparator(help->actions().value(1, nullptr));
  connect(shortcuts, &QAction::triggered, this, &EditActions::showKeyboardShortcuts);
}

InterpolationMethod EditActions::interpolationMethod() const {
  const QAction* checked = method_group_->checkedAction();
  return checked ? static_cast<InterpolationMethod>(checked->data().toInt())
                 : InterpolationMethod::kLinear;
}

std::vector<TrackId> EditActions::selectedIds() const {
  std::vector<TrackId> ids(document_->selection().begin(), document_->selection().end());
  std::sort(ids.begin(), ids.end());
  return ids;
}

const Track* EditActions::singleSelected() const {
  if (document_->selection().size() != 1) return nullptr;
  return document_->tracks().Find(*document_->selection().begin());
}

void EditActions::updateActions() {
  const std::vector<TrackId> ids = selectedIds();
  const FrameIndex frame = document_->currentFrame();
  const Track* one = singleSelected();
  split_->setEnabled(one && frame > one->FirstFrame() && frame <= one->LastFrame());
  merge_->setEnabled(ids.size() == 2);
  bool swappable = false;
  if (ids.size() == 2) {
    for (TrackId id : ids) {
      const Track* track = document_->tracks().Find(id);
      swappable = swappable || (track && track->LastFrame() >= frame);
    }
  }
  swap_->setEnabled(swappable);
  relabel_->setEnabled(one != nullptr);
  delete_->setEnabled(!ids.empty());
  delete_->setText(ids.size() > 1 ? tr("&Delete %n Tracks", nullptr, static_cast<int>(ids.size()))
                                  : tr("&Delete Track"));
  delete_points_->setEnabled(one != nullptr);
  const bool all_verified = !ids.empty() && std::all_of(ids.begin(), ids.end(), [this](TrackId id) {
    const Track* track = document_->tracks().Find(id);
    return track && track->VerifiedPoints() == Verification::kAll;
  });
  verify_->setEnabled(!ids.empty());
  verify_->setChecked(all_verified);
  bool in_gap = false;
  if (one && frame > one->FirstFrame() && frame < one->LastFrame()) in_gap = !one->At(frame);
  interpolate_->setEnabled(in_gap);
  const bool metric = document_->rig() && document_->rig()->HasMetric();
  add_point_->setEnabled(metric);
  ground_truth_->setEnabled(metric);
  new_track_->setEnabled(metric);
  track_start_->setEnabled(one != nullptr);
  track_end_->setEnabled(one != nullptr);
}

QString EditActions::disabledReason(const QAction* action) const {
  if (action->isEnabled()) return {};
  if (document_->isReadOnly()) return document_->readOnlyText();
  if (action == split_) {
    return tr("Split needs one selected track that goes on at the current frame.");
  }
  if (action == merge_) return tr("Merge needs two selected tracks.");
  if (action == swap_) {
    return tr("Swap needs two selected tracks, one of them still present at the current frame.");
  }
  if (action == relabel_) return tr("Relabel needs one selected track.");
  if (action == delete_) return tr("Select the tracks to delete first.");
  if (action == delete_points_) return tr("Delete Points needs one selected track.");
  if (action == verify_) return tr("Select the tracks to verify first.");
  if (action == interpolate_) {
    return tr("Interpolate needs one selected track with a gap at the current frame.");
  }
  return {};
}

bool EditActions::eventFilter(QObject* watched, QEvent* event) {
  if (watched == window_ && event->type() == QEvent::KeyPress) {
    const auto* key = static_cast<QKeyEvent*>(event);
    const QKeySequence pressed(key->keyCombination());
    for (const QAction* action :
         {split_, merge_, swap_, relabel_, delete_, delete_points_, verify_, interpolate_}) {
      if (action->isEnabled() || action->shortcut() != pressed) continue;
      window_->statusBar()->showMessage(disabledReason(action), kStatusMilliseconds);
      return true;
    }
  }
  return QObject::eventFilter(watched, event);
}

bool EditActions::push(const std::function<TrackEdit()>& make, const QString& text,
                       std::optional<QSet<TrackId>> selection_after) {
  if (const std::optional<QString> refusal =
          document_->editTracks(make, text, std::move(selection_after))) {
    showRefusal(*refusal);
    return false;
  }
  window_->statusBar()->showMessage(text, kStatusMilliseconds);
  return true;
}

void EditActions::showRefusal(const QString& message) {
  window_->statusBar()->showMessage(message, kStatusMilliseconds);
  // Non-blocking, so keyboard-driven work and tests carry on.
  auto* box =
      new QMessageBox(QMessageBox::Warning, tr("Edit refused"), message, QMessageBox::Ok, window_);
  box->setObjectName("EditRefusedDialog");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setWindowModality(Qt::WindowModal);
  box->open();
}

bool EditActions::splitSelected() {
  const Track* track = singleSelected();
  if (!track) return false;
  const TrackId id = track->id;
  const FrameIndex frame = document_->currentFrame();
  const TrackId new_id = document_->tracks().NextFreeId();
  return push([&] { return SplitTrack(document_->tracks(), id, frame, new_id); },
              tr("Split track %1 at frame %2").arg(id).arg(frame), QSet<TrackId>{id, new_id});
}

bool EditActions::mergeSelected(const MergeOptions& options) {
  const std::vector<TrackId> ids = selectedIds();
  if (ids.size() != 2) return false;
  return push(
      [&] { return MergeTracks(document_->tracks(), ids[0], ids[1], options, document_->rig()); },
      tr("Merge track %1 into track %2").arg(ids[1]).arg(ids[0]), QSet<TrackId>{ids[0]});
}

bool EditActions::swapSelected() {
  const std::vector<TrackId> ids = selectedIds();
  if (ids.size() != 2) return false;
  const FrameIndex frame = document_->currentFrame();
  return push([&] { return SwapTracks(document_->tracks(), ids[0], ids[1], frame); },
              tr("Swap tracks %1 and %2 from frame %3").arg(ids[0]).arg(ids[1]).arg(frame));
}

bool EditActions::relabel(TrackId id, std::optional<TrackId> new_id,
                          std::optional<std::string> label) {
  const TrackId result = new_id.value_or(id);
  QString text = new_id && *new_id != id ? tr("Relabel track %1 as %2").arg(id).arg(*new_id)
                                         : tr("Relabel track %1").arg(id);
  if (label) text += tr(" '%1'").arg(QString::fromStdString(*label));
  return push([&] { return RelabelTrack(document_->tracks(), id, new_id, label); }, text,
              QSet<TrackId>{result});
}

bool EditActions::deleteSelected() {
  const std::vector<TrackId> ids = selectedIds();
  if (ids.empty()) return false;
  // A person's checked work is not thrown away on one key press.
  std::vector<TrackId> verified;
  for (TrackId id : ids) {
    const Track* track = document_->tracks().Find(id);
    if (track && track->VerifiedPoints() != Verification::kNone) verified.push_back(id);
  }
  if (!verified.empty() && !document_->isReadOnly()) {
    QMessageBox box(QMessageBox::Question, tr("Delete Verified Tracks"),
                    verified.size() == 1
                        ? tr("Track %1 is verified: a person checked it.").arg(verified[0])
                        : tr("%n of the selected tracks are verified: a person checked them.",
                             nullptr, static_cast<int>(verified.size())),
                    QMessageBox::Cancel, window_);
    box.setObjectName("DeleteVerifiedDialog");
    box.setInformativeText(tr("Delete anyway? Edit > Undo brings them back."));
    QPushButton* remove = box.addButton(tr("&Delete"), QMessageBox::DestructiveRole);
    remove->setObjectName("DeleteButton");
    box.setDefaultButton(QMessageBox::Cancel);
    box.exec();
    if (box.clickedButton() != remove) {
      window_->statusBar()->showMessage(tr("Nothing was deleted."), kStatusMilliseconds);
      return false;
    }
  }
  const QString text = ids.size() == 1
                           ? tr("Delete track %1").arg(ids[0])
                           : tr("Delete %n tracks", nullptr, static_cast<int>(ids.size()));
  return push(
      [&] {
        // Several tracks, one undo step.
        TrackEdit edit = DeleteTrack(document_->tracks(), ids[0]);
        for (size_t i = 1; i < ids.size(); ++i) {
          edit = ComposeEdits(edit, DeleteTrack(document_->tracks(), ids[i]));
        }
        return edit;
      },
      text);
}

bool EditActions::deletePoints(TrackId id, FrameIndex first, FrameIndex last) {
  return push([&] { return DeletePoints(document_->tracks(), id, first, last); },
              tr("Delete frames %1-%2 of track %3").arg(first).arg(last).arg(id));
}

bool EditActions::setSelectedVerified(bool verified) {
  const std::vector<TrackId> ids = selectedIds();
  if (ids.empty()) return false;
  const QString what = ids.size() == 1 ? tr("track %1").arg(ids[0])
                                       : tr("%n tracks", nullptr, static_cast<int>(ids.size()));
  const bool ok = push(
      [&] {
        TrackEdit edit = SetVerified(document_->tracks(), ids[0], verified);
        for (size_t i = 1; i < ids.size(); ++i) {
          edit = ComposeEdits(edit, SetVerified(document_->tracks(), ids[i], verified));
        }
        return edit;
      },
      verified ? tr("Verify %1").arg(what) : tr("Unverify %1").arg(what));
  updateActions();  // the check mark follows the data, also after a refusal
  return ok;
}

bool EditActions::interpolateSelectedGap(InterpolationMethod method) {
  const Track* track = singleSelected();
  if (!track) return false;
  const TrackId id = track->id;
  const FrameIndex frame = document_->currentFrame();
  const QString how = method == InterpolationMethod::kLinear ? tr("linear") : tr("cubic");
  return push(
      [&] { return InterpolateGap(document_->tracks(), id, frame, method, document_->rig()); },
      tr("Interpolate the gap of track %1 at frame %2 (%3)").arg(id).arg(frame).arg(how));
}

void EditActions::mergeDialog() {
  const std::vector<TrackId> ids = selectedIds();
  if (ids.size() != 2) return;
  QDialog dialog(window_);
  dialog.setObjectName("MergeDialog");
  dialog.setWindowTitle(tr("Merge Tracks"));
  auto* layout = new QVBoxLayout(&dialog);
  layout->addWidget(new QLabel(tr("Merge track %1 into track %2 (the result keeps id %2).\n"
                                  "Where both have a point:")
                                   .arg(ids[1])
                                   .arg(ids[0]),
                               &dialog));
  auto* group = new QButtonGroup(&dialog);
  const std::pair<QString, MergeOverlap> choices[] = {
      {tr("Keep track %1's point").arg(ids[0]), MergeOverlap::kKeepA},
      {tr("Keep track %1's point").arg(ids[1]), MergeOverlap::kKeepB},
      {tr("Average the two (3D mean, re-projected)"), MergeOverlap::kAverage}};
  const char* names[] = {"MergeKeepA", "MergeKeepB", "MergeAverage"};
  for (int i = 0; i < 3; ++i) {
    auto* button = new QRadioButton(choices[i].first, &dialog);
    button->setObjectName(names[i]);
    button->setChecked(choices[i].second == merge_options_.overlap);
    group->addButton(button, static_cast<int>(choices[i].second));
    layout->addWidget(button);
  }
  auto* join = new QCheckBox(tr("&Join the gap between them by interpolation"), &dialog);
  join->setObjectName("MergeJoinGaps");
  join->setChecked(merge_options_.join_gaps);
  layout->addWidget(join);
  auto* method = new QComboBox(&dialog);
  method->setObjectName("MergeGapMethod");
  method->addItem(tr("Linear"), static_cast<int>(InterpolationMethod::kLinear));
  method->addItem(tr("Cubic (Catmull-Rom)"), static_cast<int>(InterpolationMethod::kCatmullRom));
  method->addItem(tr("Natural cubic spline"), static_cast<int>(InterpolationMethod::kNaturalCubic));
  method->setCurrentIndex(method->findData(static_cast<int>(merge_options_.gap_method)));
  method->setEnabled(join->isChecked());
  connect(join, &QCheckBox::toggled, method, &QWidget::setEnabled);
  layout->addWidget(method);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  layout->addWidget(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  merge_options_.overlap = static_cast<MergeOverlap>(group->checkedId());
  merge_options_.join_gaps = join->isChecked();
  merge_options_.gap_method = static_cast<InterpolationMethod>(method->currentData().toInt());
  mergeSelected(merge_options_);
}

void EditActions::relabelDialog() {
  const Track* track = singleSelected();
  if (!track) return;
  const TrackId id = track->id;
  QDialog dialog(window_);
  dialog.setObjectName("RelabelDialog");
  dialog.setWindowTitle(tr("Relabel Track %1").arg(id));
  auto* form = new QFormLayout(&dialog);
  auto* id_spin = new QSpinBox(&dialog);
  id_spin->setObjectName("RelabelIdSpin");
  id_spin->setRange(0, std::numeric_limits<int>::max());
  id_spin->setValue(static_cast<int>(id));
  form->addRow(tr("&Id:"), id_spin);
  auto* label_edit = new QLineEdit(QString::fromStdString(track->label), &dialog);
  label_edit->setObjectName("RelabelLabelEdit");
  label_edit->setPlaceholderText(tr("free text, e.g. a category"));
  form->addRow(tr("&Label:"), label_edit);
  auto* problem = new QLabel(&dialog);
  problem->setObjectName("RelabelMessage");
  problem->setStyleSheet("color: #d04040");
  form->addRow(problem);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto check = [&, id] {
    const TrackId wanted = id_spin->value();
    const bool taken = wanted != id && document_->tracks().Find(wanted) != nullptr;
    problem->setText(taken ? tr("Track %1 already exists: choose a free id (next free: %2).")
                                 .arg(wanted)
                                 .arg(document_->tracks().NextFreeId())
                           : QString());
    buttons->button(QDialogButtonBox::Ok)->setEnabled(!taken);
  };
  connect(id_spin, &QSpinBox::valueChanged, &dialog, check);
  check();
  if (dialog.exec() != QDialog::Accepted || !document_->tracks().Find(id)) return;
  const TrackId new_id = id_spin->value();
  const std::string label = label_edit->text().toStdString();
  const bool label_changed = label != document_->tracks().Find(id)->label;
  if (new_id == id && !label_changed) return;
  relabel(id, new_id != id ? std::optional<TrackId>(new_id) : std::nullopt,
          label_changed ? std::optional<std::string>(label) : std::nullopt);
}

void EditActions::deletePointsDialog() {
  const Track* track = singleSelected();
  if (!track) return;
  const TrackId id = track->id;
  QDialog dialog(window_);
  dialog.setObjectName("DeletePointsDialog");
  dialog.setWindowTitle(tr("Delete Points of Track %1").arg(id));
  auto* form = new QFormLayout(&dialog);
  auto* first = new QSpinBox(&dialog);
  first->setObjectName("DeleteFirstSpin");
  auto* last = new QSpinBox(&dialog);
  last->setObjectName("DeleteLastSpin");
  for (QSpinBox* spin : {first, last}) spin->setRange(track->FirstFrame(), track->LastFrame());
  first->setValue(std::clamp(document_->currentFrame(), track->FirstFrame(), track->LastFrame()));
  last->setValue(track->LastFrame());
  form->addRow(tr("&From frame:"), first);
  form->addRow(tr("&To frame:"), last);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;
  deletePoints(id, first->value(), last->value());
}

void EditActions::stepTrack(int direction) {
  const std::vector<Track>& tracks = document_->tracks().tracks();
  if (tracks.empty()) return;
  const Track* current = singleSelected();
  size_t index = 0;
  if (current) {
    const size_t at = static_cast<size_t>(current - tracks.data());
    index = (at + tracks.size() + direction) % tracks.size();
  } else if (direction < 0) {
    index = tracks.size() - 1;
  }
  const TrackId id = tracks[index].id;
  document_->setSelection({id});
  document_->requestFocus({id});
  window_->statusBar()->showMessage(tr("Track %1 (frames %2-%3)")
                                        .arg(id)
                                        .arg(tracks[index].FirstFrame())
                                        .arg(tracks[index].LastFrame()),
                                    kStatusMilliseconds);
}

void EditActions::jumpToTrackEnd(bool last) {
  const Track* track = singleSelected();
  if (!track) return;
  document_->setCurrentFrame(last ? track->LastFrame() : track->FirstFrame());
  document_->requestFocus({track->id});
}

std::vector<EditActions::ShortcutRow> EditActions::shortcutRows() const {
  std::vector<ShortcutRow> rows;
  QSet<const QAction*> seen;
  for (const QAction* action : window_->findChildren<QAction*>()) {
    if (action->shortcuts().isEmpty() || seen.contains(action)) continue;
    seen.insert(action);
    QStringList keys;
    for (const QKeySequence& key : action->shortcuts()) {
      keys << key.toString(QKeySequence::NativeText);
    }
    QString text = PlainText(action->text());
    if (text.isEmpty()) text = action->objectName();
    rows.push_back({MenuPath(action), text, keys.join(tr(" or "))});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const ShortcutRow& a, const ShortcutRow& b) {
    return a.menu != b.menu ? a.menu < b.menu : a.text < b.text;
  });
  return rows;
}

void EditActions::showKeyboardShortcuts() {
  auto* dialog = new QDialog(window_);
  dialog->setObjectName("KeyboardShortcutsDialog");
  dialog->setWindowTitle(tr("Keyboard Shortcuts"));
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  auto* layout = new QVBoxLayout(dialog);
  auto* filter = new QLineEdit(dialog);
  filter->setPlaceholderText(tr("Filter"));
  filter->setClearButtonEnabled(true);
  layout->addWidget(filter);
  const std::vector<ShortcutRow> rows = shortcutRows();
  // Mouse gestures of the image views, which no action carries.
  const std::pair<QString, QString> gestures[] = {
      {tr("Drag a track's marker: correct the point (re-triangulated, snaps to a detection)"),
       tr("Left drag")},
      {tr("Drag a marker without snapping"), tr("Shift+Left drag")},
      {tr("Select a track / add it to the selection"), tr("Click / Ctrl+Click")},
      {tr("Pan / zoom the image"), tr("Drag off the markers / Wheel")},
      {tr("Adding a point: take back the left click"), tr("Right click")}};
  auto* table = new QTableWidget(static_cast<int>(rows.size() + std::size(gestures)), 3, dialog);
  table->setObjectName("ShortcutTable");
  table->setHorizontalHeaderLabels({tr("Menu"), tr("Command"), tr("Shortcut")});
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  int row = 0;
  for (const ShortcutRow& r : rows) {
    table->setItem(row, 0, new QTableWidgetItem(r.menu));
    table->setItem(row, 1, new QTableWidgetItem(r.text));
    table->setItem(row, 2, new QTableWidgetItem(r.shortcuts));
    ++row;
  }
  for (const auto& [text, keys] : gestures) {
    table->setItem(row, 0, new QTableWidgetItem(tr("Image views")));
    table->setItem(row, 1, new QTableWidgetItem(text));
    table->setItem(row, 2, new QTableWidgetItem(keys));
    ++row;
  }
  // Menu and Shortcut as wide as their longest entry, Command takes the rest
  // and wraps, so the Shortcut column is never cut off or scrolled away.
  table->setWordWrap(true);
  table->setTextElideMode(Qt::ElideNone);
  table->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  QHeaderView* header = table->horizontalHeader();
  header->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  header->setSectionResizeMode(1, QHeaderView::Stretch);
  header->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(table);
  connect(filter, &QLineEdit::textChanged, table, [table](const QString& text) {
    for (int r = 0; r < table->rowCount(); ++r) {
      bool match = text.isEmpty();
      for (int c = 0; c < 3 && !match; ++c) {
        match = table->item(r, c)->text().contains(text, Qt::CaseInsensitive);
      }
      table->setRowHidden(r, !match);
    }
  });
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
  connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
  layout->addWidget(buttons);
  // Room for Menu, Shortcut and a readable Command column, within the screen.
  const int fixed = header->sectionSize(0) + header->sectionSize(2);
  const int command = table->fontMetrics().averageCharWidth() * 48;
  int width = fixed + command + table->verticalScrollBar()->sizeHint().width() +
              2 * table->frameWidth() + layout->contentsMargins().left() +
              layout->contentsMargins().right();
  if (const QScreen* screen = window_->screen()) {
    width = std::min(width, screen->availableGeometry().width() - 40);
  }
  dialog->resize(std::max(width, 720), 640);
  dialog->show();
}

}  // namespace swarmtrack
