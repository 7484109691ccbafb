// Project files, the unsaved-changes prompt, export/import and autosave with
// crash recovery, through the GUI's own code paths (ProjectActions, the
// dialogs, and the real swarmtrack binary for the killed-process test).
#include "core/project/project.h"

#include "app/calibration_wizard.h"
#include "app/edit_actions.h"
#include "app/export_dialog.h"
#include "app/main_window.h"
#include "app/project_actions.h"
#include "app/run_actions.h"
#include "core/calibration/rig_io.h"
#include "core/io/detections.h"
#include "core/project/options_json.h"
#include "core/project/rig_fit.h"
#include "core/tracks/tracks_csv.h"
#include "tests/gui/gui_fixture.h"
#include "widgets/document/document.h"
#include "widgets/panels/evaluation_panel.h"
#include "widgets/panels/review_actions.h"
#include "widgets/panels/review_queue_model.h"
#include "widgets/panels/review_queue_panel.h"
#include "widgets/tasks/file_read_task.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <map>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace swarmtrack {
namespace {

std::string ToPath(const QString& path) { return QFile::encodeName(path).toStdString(); }

void WriteText(const QString& path, const std::string& text) {
  std::ofstream(ToPath(path), std::ios::binary) << text;
}

// A fixture as files, the way a user has them: folder/left and folder/right
// (PNG frames), folder/rig.yml, folder/left.csv and folder/right.csv
// (detections) and folder/truth.csv (the fixture's tracks as ground truth).
void WriteFixtureFiles(const GuiFixture& fixture, const QString& folder) {
  for (const char* camera : {"left", "right"}) {
    ASSERT_TRUE(QDir().mkpath(folder + "/" + camera));
    const auto& images = QString(camera) == "left" ? fixture.left_images : fixture.right_images;
    for (size_t f = 0; f < images.size(); ++f) {
      const QString file = QString("%1/%2/%3.png").arg(folder, camera).arg(f, 6, 10, QChar('0'));
      ASSERT_TRUE(cv::imwrite(ToPath(file), images[f]));
    }
  }
  WriteRig(ToPath(folder + "/rig.yml"), fixture.rig);
  WriteDetectionsCsv(ToPath(folder + "/left.csv"), fixture.left);
  WriteDetectionsCsv(ToPath(folder + "/right.csv"), fixture.right);
  WriteTracksCsv(ToPath(folder + "/truth.csv"), fixture.tracks);
}

// The fixture's rig with 640x480 cameras: it does not fit the fixture's 800x800 images.
StereoRig SmallRig(const GuiFixture& fixture) {
  StereoRig rig = fixture.rig;
  for (int camera = 0; camera < 2; ++camera) {
    rig.camera(camera).width = 640;
    rig.camera(camera).height = 480;
  }
  return rig;
}

// The fixture's rig in a world 1.1 times larger: it fits, and the same
// pixels triangulate to 1.1 times the positions.
StereoRig ScaledRig(const GuiFixture& fixture) {
  StereoRig rig = fixture.rig;
  rig.left.t *= 1.1;
  rig.right.t *= 1.1;
  rig.UpdateFundamental();
  return rig;
}

// The text of the error dialog the window shows (non-blocking), then closes it.
QString TakeErrorText(QWidget* window) {
  QString text;
  for (QMessageBox* box : window->findChildren<QMessageBox*>("ErrorDialog")) {
    text += box->text();
    box->close();
  }
  QTest::qWait(10);
  return text;
}

class ProjectGuiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    fixture_ = MakeHelixFixture(6, 20, false);
    // Some verified points and a label, so the formats have something to keep or lose.
    fixture_.tracks.Find(1)->label = "fly, the first";
    for (TrackPoint& point : fixture_.tracks.Find(2)->points) point.flags |= kFlagVerified;
  }

  std::unique_ptr<MainWindow> NewWindow() {
    auto window = std::make_unique<MainWindow>();
    window->projectActions()->setPromptOnClose(false);
    return window;
  }

  QString Path(const QString& name) const { return dir_.filePath(name); }

  QTemporaryDir dir_;
  GuiFixture fixture_;
};

TEST_F(ProjectGuiTest, SaveReopenEqual) {
  auto window = NewWindow();
  Document* document = window->document();
  LoadFixture(fixture_, document);
  DetectionOptions detection;
  detection.min_area = 5;
  detection.polarity = Polarity::kBrightOnDark;
  document->setDetectionOptions(detection);
  ReconstructionRunOptions reconstruction;
  reconstruction.method = ReconstructionMethod::kTr;
  reconstruction.joint.num_slots = 12;
  document->setReconstructionOptions(reconstruction);
  TrackSet edited = document->tracks();
  edited.Remove(3);
  document->replaceTracks(edited, "edit");
  document->setCurrentFrame(7);
  document->setSelection({2, 4});
  EXPECT_TRUE(window->projectActions()->isModified());
  EXPECT_TRUE(window->isWindowModified());

  ASSERT_TRUE(window->projectActions()->saveAs(Path("p.swarmproj")));
  EXPECT_FALSE(window->projectActions()->isModified());
  EXPECT_FALSE(window->isWindowModified());
  EXPECT_TRUE(window->windowTitle().startsWith("p.swarmproj"))
      << window->windowTitle().toStdString();
  EXPECT_TRUE(QFile::exists(Path("p.tracks.csv")));
  // The fixture's rig and detections exist only in memory: written beside the project.
  EXPECT_TRUE(QFile::exists(Path("p.rig.yml")));
  EXPECT_TRUE(QFile::exists(Path("p.left-detections.csv")));
  std::ifstream in(ToPath(Path("p.swarmproj")));
  const nlohmann::json root = nlohmann::json::parse(in);
  EXPECT_EQ(root["tracks"], "p.tracks.csv");
  EXPECT_EQ(root["inputs"]["rig"], "p.rig.yml");
  EXPECT_EQ(root["version"], 1);
  EXPECT_TRUE(QSettings()
                  .value("mainWindow/recentFiles")
                  .toStringList()
                  .contains("project|" + QFileInfo(Path("p.swarmproj")).absoluteFilePath()));

  auto reopened = NewWindow();
  ASSERT_TRUE(reopened->projectActions()->openProjectFile(Path("p.swarmproj")));
  Document* other = reopened->document();
  EXPECT_EQ(other->tracks(), edited);
  EXPECT_EQ(QFileInfo(other->rigPath()).absoluteFilePath(),
            QFileInfo(Path("p.rig.yml")).absoluteFilePath());
  ASSERT_NE(other->rig(), nullptr);
  EXPECT_TRUE(other->rig()->left.K.isApprox(fixture_.rig.left.K, 1e-12));
  EXPECT_EQ(other->detections(View::kLeft).TotalCount(), fixture_.left.TotalCount());
  EXPECT_EQ(DetectionOptionsTable().ToJson(other->detectionOptions()),
            DetectionOptionsTable().ToJson(detection));
  EXPECT_EQ(ReconstructionRunOptionsTable().ToJson(other->reconstructionOptions()),
            ReconstructionRunOptionsTable().ToJson(reconstruction));
  EXPECT_EQ(other->currentFrame(), 7);
  EXPECT_EQ(other->selection(), (QSet<TrackId>{2, 4}));
  EXPECT_FALSE(reopened->projectActions()->isModified());
  EXPECT_EQ(reopened->projectActions()->projectPath(),
            QFileInfo(Path("p.swarmproj")).absoluteFilePath());
  // Undo history does not survive a reopen, and nothing is modified.
  EXPECT_EQ(other->undoStack()->count(), 0);

  // Save again (Ctrl+S goes to the same file) after an edit.
  TrackSet again = other->tracks();
  again.Remove(4);
  other->replaceTracks(again, "edit");
  reopened->findChild<QAction*>("SaveProjectAction")->trigger();
  EXPECT_FALSE(reopened->projectActions()->isModified());
  EXPECT_EQ(ReadTracksCsv(ToPath(Path("p.tracks.csv"))), again);
}

TEST_F(ProjectGuiTest, NewerVersionIsRefusedAndNothingChanges) {
  auto window = NewWindow();
  LoadFixture(fixture_, window->document());
  const TrackSet before = window->document()->tracks();
  WriteText(Path("project.swarmproj"),
            R"({"format": "swarmtrack-project", "version": 3, "inputs": {}})");
  EXPECT_FALSE(window->projectActions()->openProjectFile(Path("project.swarmproj")));
  const QString text = TakeErrorText(window.get());
  EXPECT_TRUE(
      text.contains("project.swarmproj was written by a newer SwarmTrack (format 3); "
                    "this version reads format 1"))
      << text.toStdString();
  EXPECT_EQ(window->document()->tracks(), before);
  EXPECT_TRUE(window->projectActions()->projectPath().isEmpty());

  // A project whose tracks file is broken changes nothing either.
  Project project;
  project.tracks = ToPath(Path("broken.csv"));
  WriteText(Path("broken.csv"), "track_id,frame,x,y,z\n0,0,1,2,3\n0,oops,1,2,3\n");
  WriteProject(ToPath(Path("broken.swarmproj")), project);
  EXPECT_FALSE(window->projectActions()->openProjectFile(Path("broken.swarmproj")));
  EXPECT_TRUE(TakeErrorText(window.get()).contains("broken.csv, line 3"))
      << "file and line number expected";
  EXPECT_EQ(window->document()->tracks(), before);
}

// Issue 23: a file whose read blocks (here a FIFO nobody writes, as a file on
// a stalled network share behaves) never freezes the window: the read runs
// on a worker, the status bar shows it with Cancel, and Cancel leaves the open
// project exactly as it was, for a project, a rig and tracks alike.
TEST_F(ProjectGuiTest, AReadThatBlocksNeverFreezesTheWindowAndCancelChangesNothing) {
  auto window = NewWindow();
  LoadFixture(fixture_, window->document());
  Document* document = window->document();
  const TrackSet tracks_before = document->tracks();
  const int undo_before = document->undoStack()->count();
  ASSERT_NE(document->rig(), nullptr);
  const Eigen::Matrix3d F_before = document->rig()->F;
  FileReadTask* reads = window->fileReads();

  const auto open_blocked = [&](const QString& name,
                                const std::function<bool(const QString&)>& open) {
    SCOPED_TRACE(name.toStdString());
    const QString fifo = Path(name);
    ASSERT_EQ(::mkfifo(ToPath(fifo).c_str(), 0600), 0);
    bool ticked = false;
    bool saw_progress = false;
    QTimer::singleShot(30, [&] { ticked = true; });  // events go on while the read blocks
    QTimer::singleShot(150, [&] {
      saw_progress = reads->isRunning() && !reads->progressWidget()->isHidden() &&
                     reads->runningWhat().contains(name);
      reads->progressWidget()->findChild<QToolButton*>("FileReadCancel")->click();
    });
    EXPECT_FALSE(open(fifo));
    EXPECT_TRUE(ticked);
    EXPECT_TRUE(saw_progress);
    EXPECT_TRUE(reads->progressWidget()->isHidden());
    // Release the worker: it reads an empty file and its result is dropped.
    const int writer = ::open(ToPath(fifo).c_str(), O_WRONLY | O_NONBLOCK);
    ASSERT_GE(writer, 0) << "the worker should be blocked opening the FIFO";
    ::close(writer);
    QElapsedTimer timer;
    timer.start();
    while (FileReadTask::AnyReadStillRunning() && timer.elapsed() < 5000) QTest::qWait(10);
    EXPECT_FALSE(FileReadTask::AnyReadStillRunning());
    QTest::qWait(50);
    EXPECT_TRUE(TakeErrorText(window.get()).isEmpty()) << "a cancelled read shows no error";
    EXPECT_EQ(document->tracks(), tracks_before);
    EXPECT_EQ(document->undoStack()->count(), undo_before);
    ASSERT_NE(document->rig(), nullptr);
    EXPECT_EQ(document->rig()->F, F_before);
    EXPECT_TRUE(window->projectActions()->projectPath().isEmpty());
  };
  open_blocked("stalled.swarmproj", [&](const QString& path) {
    return window->projectActions()->openProjectFile(path);
  });
  open_blocked("stalled_rig.yml",
               [&](const QString& path) { return window->openCalibration(path); });
  open_blocked("stalled_tracks.csv", [&](const QString& path) { return window->openTracks(path); });
  open_blocked("stalled_truth.csv",
               [&](const QString& path) { return window->openGroundTruth(path); });
}

void ExpectSamePositions(const TrackSet& a, const TrackSet& b, double tolerance) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t t = 0; t < a.size(); ++t) {
    const Track& x = a.tracks()[t];
    const Track& y = b.tracks()[t];
    ASSERT_EQ(x.points.size(), y.points.size());
    for (size_t i = 0; i < x.points.size(); ++i) {
      EXPECT_EQ(x.points[i].frame, y.points[i].frame);
      EXPECT_LT((x.points[i].position - y.points[i].position).norm(), tolerance);
      EXPECT_LT((x.points[i].left - y.points[i].left).norm(), 1e-6);
      EXPECT_LT((x.points[i].right - y.points[i].right).norm(), 1e-6);
    }
  }
}

TEST_F(ProjectGuiTest, ExportThenImportRoundTripsEveryFormat) {
  auto window = NewWindow();
  Document* document = window->document();
  LoadFixture(fixture_, document);
  const TrackSet original = document->tracks();
  ProjectActions* actions = window->projectActions();
  struct Case {
    TracksFormat format;
    const char* file;
  };
  for (const Case& c :
       {Case{TracksFormat::kCsv, "t.csv"}, Case{TracksFormat::kJson, "t.json"},
        Case{TracksFormat::kXyzpts, "t_xyzpts.csv"}, Case{TracksFormat::kXypts, "t_xypts.csv"}}) {
    SCOPED_TRACE(c.file);
    ASSERT_TRUE(actions->exportTracks(Path(c.file), c.format, TrackSelection()));
    EXPECT_EQ(ProjectActions::DetectTracksFormat(Path(c.file)), c.format);
    const int steps = document->undoStack()->index();
    ASSERT_TRUE(actions->importTracks(Path(c.file), c.format));
    EXPECT_EQ(document->undoStack()->index(), steps + 1);  // one undoable step
    if (c.format == TracksFormat::kCsv || c.format == TracksFormat::kJson) {
      EXPECT_EQ(document->tracks(), original);
    } else {
      // DLTdv keeps no ids, labels, flags or detection indices: points only.
      ExpectSamePositions(document->tracks(), original, 1e-6);
    }
    document->undoStack()->undo();
    EXPECT_EQ(document->tracks(), original);
  }

  // The verified-only export keeps track 2's points only.
  ASSERT_TRUE(actions->exportTracks(Path("verified.csv"), TracksFormat::kCsv,
                                    TrackSelection::Parse("verified")));
  const TrackSet verified = ReadTracksCsv(ToPath(Path("verified.csv")));
  ASSERT_EQ(verified.size(), 1u);
  EXPECT_EQ(verified.tracks()[0], *original.Find(2));

  // The JSON export carries the project's parameters.
  std::ifstream in(ToPath(Path("t.json")));
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["parameters"]["reconstruction"]["method"], "joint");
  EXPECT_TRUE(json["rig"].is_object());
}

TEST_F(ProjectGuiTest, ExportDialogExportsTheSelection) {
  auto window = NewWindow();
  window->show();
  Document* document = window->document();
  LoadFixture(fixture_, document);
  document->setSelection({1, 4});
  AnswerNextModal([this](QWidget* modal) {
    auto* dialog = qobject_cast<ExportDialog*>(modal);
    ASSERT_NE(dialog, nullptr);
    dialog->formatCombo()->setCurrentIndex(
        dialog->formatCombo()->findData(static_cast<int>(TracksFormat::kJson)));
    dialog->findChild<QRadioButton*>("ExportSelected")->setChecked(true);
    dialog->pathEdit()->setText(Path("selected.json"));
    dialog->accept();
  });
  window->findChild<QAction*>("ExportAction")->trigger();
  const TracksJson read = ReadTracksJson(ToPath(Path("selected.json")));
  ASSERT_EQ(read.tracks.size(), 2u);
  EXPECT_EQ(read.tracks.tracks()[0], *document->tracks().Find(1));
  EXPECT_EQ(read.tracks.tracks()[1], *document->tracks().Find(4));
  EXPECT_EQ(read.metadata.units, fixture_.rig.units);
}

TEST_F(ProjectGuiTest, MalformedImportChangesNothing) {
  auto window = NewWindow();
  Document* document = window->document();
  LoadFixture(fixture_, document);
  const TrackSet before = document->tracks();
  const int steps = document->undoStack()->count();
  ProjectActions* actions = window->projectActions();

  WriteText(Path("bad.csv"), "track_id,frame,x,y,z\n0,0,0.1,0.2,0.3\n0,1,0.1,zz,0.3\n");
  EXPECT_FALSE(actions->importTracks(Path("bad.csv"), TracksFormat::kCsv));
  EXPECT_TRUE(TakeErrorText(window.get()).contains("line 3")) << "the line number";

  WriteText(Path("bad_xyzpts.csv"), "pt1_X,pt1_Y,pt1_Z\n0.1,0.2,0.3\nNaN,NaN,NaN\n0.1,0.2\n");
  EXPECT_FALSE(actions->importTracks(Path("bad_xyzpts.csv"), TracksFormat::kXyzpts));
  EXPECT_TRUE(TakeErrorText(window.get()).contains("line 4"));

  WriteText(Path("bad_xypts.csv"), "pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X\n1,2,3\n");
  EXPECT_FALSE(actions->importTracks(Path("bad_xypts.csv"), TracksFormat::kXypts));
  EXPECT_FALSE(TakeErrorText(window.get()).isEmpty());

  EXPECT_EQ(document->tracks(), before);
  EXPECT_EQ(document->undoStack()->count(), steps);
  EXPECT_FALSE(ProjectActions::DetectTracksFormat(Path("missing.csv")).has_value());
}

TEST_F(ProjectGuiTest, ClosingWithUnsavedChangesAsks) {
  auto window = std::make_unique<MainWindow>();
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  Document* document = window->document();
  LoadFixture(fixture_, document);
  // Unmodified: closes without asking.
  EXPECT_FALSE(window->projectActions()->isModified());

  TrackSet edited = document->tracks();
  edited.Remove(0);
  document->replaceTracks(edited, "edit");
  QString asked;
  AnswerNextModal([&asked](QWidget* modal) {
    asked = modal->objectName();
    auto* box = qobject_cast<QMessageBox*>(modal);
    ASSERT_NE(box, nullptr);
    box->button(QMessageBox::Cancel)->click();
  });
  EXPECT_FALSE(window->close());
  EXPECT_EQ(asked, "UnsavedChangesDialog");
  EXPECT_TRUE(window->isVisible());
  EXPECT_EQ(document->tracks(), edited);

  // New Project asks too; Cancel keeps everything.
  asked.clear();
  AnswerNextModal([&asked](QWidget* modal) {
    asked = modal->objectName();
    qobject_cast<QMessageBox*>(modal)->button(QMessageBox::Cancel)->click();
  });
  window->findChild<QAction*>("NewProjectAction")->trigger();
  EXPECT_EQ(asked, "UnsavedChangesDialog");

  AnswerNextModal([](QWidget* modal) {
    qobject_cast<QMessageBox*>(modal)->button(QMessageBox::Discard)->click();
  });
  EXPECT_TRUE(window->close());
}

TEST_F(ProjectGuiTest, AutosaveWritesRecoveryFilesAndSaveRemovesThem) {
  auto window = NewWindow();
  Document* document = window->document();
  LoadFixture(fixture_, document);
  ProjectActions* actions = window->projectActions();
  actions->setAutosaveInterval(50);
  QSignalSpy autosaved(actions, &ProjectActions::autosaved);
  QTest::qWait(150);
  EXPECT_EQ(autosaved.count(), 0) << "nothing to save while unmodified";

  TrackSet edited = document->tracks();
  edited.Remove(5);
  document->replaceTracks(edited, "edit");
  ASSERT_TRUE(autosaved.wait(5000));
  const QString folder = actions->recoveryFolder();
  EXPECT_TRUE(folder.startsWith(ProjectActions::recoveryRoot()));
  EXPECT_EQ(ReadTracksCsv(ToPath(folder + "/recovery.tracks.csv")), edited);
  const Project recovery = ReadProject(ToPath(folder + "/recovery.swarmproj"));
  EXPECT_TRUE(recovery.recovery_of.empty());  // untitled
  QTest::qWait(200);
  EXPECT_EQ(autosaved.count(), 1) << "no new autosave without new changes";

  // Another window sees the live session as locked, not as a crash to recover.
  {
    auto other = NewWindow();
    EXPECT_FALSE(other->projectActions()->offerRecovery(ProjectActions::RecoveryChoice::kRestore));
    EXPECT_TRUE(QFile::exists(folder + "/recovery.swarmproj"));
  }

  ASSERT_TRUE(actions->saveAs(Path("saved.swarmproj")));
  EXPECT_FALSE(QFileInfo::exists(folder));
  EXPECT_TRUE(actions->recoveryFolder().isEmpty());
}

// Writing more than the file size limit fails half-way like a full disk
// (EFBIG instead of ENOSPC), for root too. Set in this process for one step.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) : previous_handler_(std::signal(SIGXFSZ, SIG_IGN)) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_handler_);
  }

 private:
  void (*previous_handler_)(int);
  rlimit saved_{};
};

// Every file of the folder (not below it) with its bytes.
std::map<QString, QByteArray> FolderContents(const QString& folder) {
  std::map<QString, QByteArray> contents;
  for (const QFileInfo& info : QDir(folder).entryInfoList(QDir::Files)) {
    QFile file(info.absoluteFilePath());
    EXPECT_TRUE(file.open(QIODevice::ReadOnly));
    contents[info.fileName()] = file.readAll();
  }
  return contents;
}

// A save that fails part-way puts back the files it had already replaced,
// so the previous project is intact byte for byte; so does a failed export.
TEST_F(ProjectGuiTest, SaveAndExportOnAFullDiskKeepThePreviousFiles) {
  auto window = NewWindow();
  Document* document = window->document();
  LoadFixture(fixture_, document);
  ProjectActions* actions = window->projectActions();
  ASSERT_TRUE(actions->saveAs(Path("p.swarmproj")));
  WriteText(Path("export.json"), "the previous export\n");
  const auto before = FolderContents(dir_.path());

  // A changed rig (written first, small) and changed tracks (written last, larger).
  StereoRig rig = *document->rig();
  rig.left.K(0, 0) += 1;
  document->setRig(rig, {});
  TrackSet edited = document->tracks();
  edited.Find(1)->label = "renamed";
  document->replaceTracks(edited, "edit");
  const qint64 fits = std::max({QFileInfo(Path("p.rig.yml")).size(),
                                QFileInfo(Path("p.left-detections.csv")).size(),
                                QFileInfo(Path("p.right-detections.csv")).size()}) +
                      256;
  ASSERT_GT(QFileInfo(Path("p.tracks.csv")).size(), fits)
      << "the tracks must be the file that fails";
  {
    const FileSizeLimit limit(static_cast<rlim_t>(fits));
    EXPECT_FALSE(actions->saveAs(Path("p.swarmproj")));
  }
  QString text = TakeErrorText(window.get());
  EXPECT_TRUE(text.contains("p.tracks.csv")) << text.toStdString();
  EXPECT_TRUE(text.contains("File too large")) << text.toStdString();
  EXPECT_TRUE(before == FolderContents(dir_.path())) << "a file was replaced or left behind";
  EXPECT_TRUE(actions->isModified());

  {
    const FileSizeLimit limit(256);
    EXPECT_FALSE(actions->exportTracks(Path("export.json"), TracksFormat::kJson, {}));
  }
  text = TakeErrorText(window.get());
  EXPECT_TRUE(text.contains("export.json")) << text.toStdString();
  EXPECT_TRUE(text.contains("File too large")) << text.toStdString();

  // A folder that is a regular file (ENOTDIR; chmod would not stop root).
  EXPECT_FALSE(actions->saveAs(Path("export.json") + "/q.swarmproj"));
  text = TakeErrorText(window.get());
  EXPECT_TRUE(text.contains("Not a directory")) << text.toStdString();
  EXPECT_TRUE(before == FolderContents(dir_.path())) << "a file was replaced or left behind";

  // With room again, the same save goes through.
  ASSERT_TRUE(actions->saveAs(Path("p.swarmproj")));
  EXPECT_EQ(ReadTracksCsv(ToPath(Path("p.tracks.csv"))), edited);
}

// Issue 25: New Project after work on another project starts clean. Nothing
// of project A (tracks, ground truth, detections, evaluation, review queue,
// selection, frame, parameters, undo history, recovery files) is reachable
// in project B, Undo included, and the saved B refers to none of A's files.
TEST_F(ProjectGuiTest, NewProjectLeavesNothingOfThePreviousProject) {
  const GuiFixture a = MakeHelixFixture(6, 20, true);
  WriteFixtureFiles(a, Path("a"));
  GuiFixture b = MakeHelixFixture(2, 8, true);
  b.rig.left.K(0, 0) = b.rig.right.K(0, 0) = 1500;
  WriteFixtureFiles(b, Path("b"));

  auto window = NewWindow();
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  Document* document = window->document();
  ProjectActions* actions = window->projectActions();
  ASSERT_TRUE(window->openProject(Path("a/left"), Path("a/right"), Path("a/rig.yml")));
  ASSERT_TRUE(window->openDetections(View::kLeft, Path("a/left.csv")));
  ASSERT_TRUE(window->openDetections(View::kRight, Path("a/right.csv")));
  ASSERT_TRUE(window->openGroundTruth(Path("a/truth.csv")));
  document->replaceTracks(a.tracks, "Reconstruct");
  TrackSet edited = a.tracks;
  edited.Remove(2);
  document->replaceTracks(edited, "edit");
  document->setSelection({1, 3});
  document->setCurrentFrame(9);
  DetectionOptions detection;
  detection.min_area = 7;
  document->setDetectionOptions(detection);
  window->reviewActions()->showEvaluation();
  EvaluationPanel* evaluation = window->reviewActions()->evaluationPanel();
  QTRY_VERIFY_WITH_TIMEOUT(evaluation->result() != nullptr, 20000);
  ReviewQueuePanel* review = window->reviewActions()->reviewPanel();
  QTRY_VERIFY_WITH_TIMEOUT(review->model()->rowCount() > 0, 20000);
  QSignalSpy autosaved(actions, &ProjectActions::autosaved);
  actions->setAutosaveInterval(50);
  ASSERT_TRUE(autosaved.wait(5000));
  const QString recovery_a = actions->recoveryFolder();
  ASSERT_TRUE(QFileInfo::exists(recovery_a));
  ASSERT_EQ(document->undoStack()->count(), 2);

  // File > New Project, as a user makes it.
  bool filled = false;
  AnswerNextModal([&](QWidget* modal) {
    ASSERT_EQ(modal->objectName(), "NewProjectDialog");
    modal->findChild<QLineEdit*>("NewProjectLeft")->setText(Path("b/left"));
    modal->findChild<QLineEdit*>("NewProjectRight")->setText(Path("b/right"));
    modal->findChild<QLineEdit*>("NewProjectCalibration")->setText(Path("b/rig.yml"));
    filled = true;
    qobject_cast<QDialog*>(modal)->accept();
  });
  window->findChild<QAction*>("NewProjectAction")->trigger();
  ASSERT_TRUE(filled);
  EXPECT_TRUE(TakeErrorText(window.get()).isEmpty());

  ASSERT_NE(document->rig(), nullptr);
  EXPECT_EQ(document->rig()->left.K(0, 0), 1500);
  EXPECT_EQ(document->rigPath(), Path("b/rig.yml"));
  EXPECT_EQ(document->frameCount(), 8);
  EXPECT_TRUE(document->tracks().empty());
  EXPECT_TRUE(document->groundTruth().empty());
  EXPECT_TRUE(document->groundTruthPath().isEmpty());
  for (View view : {View::kLeft, View::kRight}) {
    EXPECT_TRUE(document->detections(view).frames.empty());
    EXPECT_TRUE(document->detectionsPath(view).isEmpty());
  }
  EXPECT_TRUE(document->selection().isEmpty());
  EXPECT_EQ(document->currentFrame(), 0);
  EXPECT_EQ(DetectionOptionsTable().ToJson(document->detectionOptions()),
            DetectionOptionsTable().ToJson(DetectionOptions()));
  EXPECT_EQ(evaluation->result(), nullptr);
  EXPECT_EQ(evaluation->metricText("CT"), QString::fromUtf8("\u2013"));
  EXPECT_EQ(review->model()->rowCount(), 0);
  EXPECT_FALSE(QFileInfo::exists(recovery_a)) << "A's recovery files outlived it";
  EXPECT_TRUE(actions->recoveryFolder().isEmpty());
  EXPECT_TRUE(actions->projectPath().isEmpty());
  EXPECT_FALSE(actions->isModified());
  EXPECT_TRUE(window->windowTitle().startsWith("left[*]")) << window->windowTitle().toStdString();
  // Undo reaches nothing of A.
  EXPECT_EQ(document->undoStack()->count(), 0);
  EXPECT_FALSE(document->undoStack()->canUndo());
  window->findChild<QAction*>("UndoAction")->trigger();
  EXPECT_TRUE(document->tracks().empty());
  // The evaluation stays empty once it has looked again.
  QTest::qWait(600);
  EXPECT_EQ(evaluation->result(), nullptr);
  EXPECT_EQ(review->model()->rowCount(), 0);

  // The saved B refers to B's files only.
  ASSERT_TRUE(actions->saveAs(Path("b.swarmproj")));
  std::ifstream in(ToPath(Path("b.swarmproj")));
  const nlohmann::json root = nlohmann::json::parse(in);
  EXPECT_TRUE(root["ground_truth"].is_null()) << root.dump();
  EXPECT_TRUE(root["inputs"]["left_detections"].is_null()) << root.dump();
  EXPECT_TRUE(root["inputs"]["right_detections"].is_null()) << root.dump();
  EXPECT_EQ(root["inputs"]["rig"], "b/rig.yml");
  EXPECT_EQ(root["inputs"]["left"]["path"], "b/left");
  EXPECT_EQ(root["detection"],
            nlohmann::json::parse(DetectionOptionsTable().ToJson(DetectionOptions()).dump()));
  EXPECT_TRUE(ReadTracksCsv(ToPath(Path("b.tracks.csv"))).empty());
}

// A run of the previous project still going when the project is replaced
// (Close, Open, New) is stopped, and its result never arrives.
TEST_F(ProjectGuiTest, ARunOfThePreviousProjectNeverLandsInTheNextOne) {
  GuiFixture a = MakeHelixFixture(6, 20, true);
  WriteFixtureFiles(a, Path("a"));
  auto window = NewWindow();
  Document* document = window->document();
  ASSERT_TRUE(window->openProject(Path("a/left"), Path("a/right"), Path("a/rig.yml")));
  ASSERT_TRUE(window->openDetections(View::kLeft, Path("a/left.csv")));
  ASSERT_TRUE(window->openDetections(View::kRight, Path("a/right.csv")));
  QSignalSpy finished(window->runActions(), &RunActions::runFinished);
  ASSERT_TRUE(window->runActions()->reconstructWithDefaults());
  ASSERT_TRUE(window->runActions()->isRunning());
  ASSERT_TRUE(window->projectActions()->closeProject());
  EXPECT_FALSE(window->runActions()->isRunning());
  ASSERT_EQ(finished.count(), 1);
  EXPECT_EQ(finished.at(0).at(0).value<RunStatus>(), RunStatus::kCancelled);
  QTest::qWait(1500);
  EXPECT_EQ(finished.count(), 1);
  EXPECT_TRUE(document->tracks().empty());
  EXPECT_EQ(document->undoStack()->count(), 0);
  EXPECT_EQ(document->rig(), nullptr);
  EXPECT_EQ(document->frameSource(View::kLeft), nullptr);
  EXPECT_EQ(document->frameCount(), 1);
  // A new run can start at once on the next project.
  ASSERT_TRUE(window->openProject(Path("a/left"), Path("a/right"), Path("a/rig.yml")));
  ASSERT_TRUE(window->runActions()->startDetection(DetectionOptions()));
  QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 60000);
  EXPECT_EQ(finished.at(1).at(0).value<RunStatus>(), RunStatus::kSuccess);
  EXPECT_GT(document->detections(View::kLeft).TotalCount(), 0);
}

// Issue 25: Open Calibration and the calibration wizard's "Use it" refuse a
// rig whose image sizes differ from the images, with the CLI's message, and
// change nothing; a rig that fits is one undoable step.
TEST_F(ProjectGuiTest, ARigThatDoesNotFitTheImagesIsRefused) {
  const GuiFixture a = MakeHelixFixture(6, 10, true);
  WriteFixtureFiles(a, Path("a"));
  WriteRig(ToPath(Path("small.yml")), SmallRig(a));
  WriteRig(ToPath(Path("scaled.yml")), ScaledRig(a));
  auto window = NewWindow();
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  Document* document = window->document();
  ProjectActions* actions = window->projectActions();
  ASSERT_TRUE(window->openProject(Path("a/left"), Path("a/right"), Path("a/rig.yml")));
  document->replaceTracks(a.tracks, "Reconstruct");
  ASSERT_TRUE(actions->saveAs(Path("a.swarmproj")));
  const int steps = document->undoStack()->index();

  // The message of the CLI (swarmtrack detect/reconstruct --rig): one core check.
  const std::optional<Error> expected =
      RigImageMismatch(SmallRig(a), ToPath(Path("small.yml")), document->frameSource(View::kLeft),
                       document->frameSource(View::kRight));
  ASSERT_TRUE(expected.has_value());
  const QString cli_message = QString::fromStdString(expected->what());
  EXPECT_TRUE(cli_message.contains("the left images '" + Path("a/left") +
                                   "' are 800x800 pixels but the rig expects 640x480"))
      << cli_message.toStdString();
  auto expect_unchanged = [&] {
    EXPECT_EQ(document->rigPath(), Path("a/rig.yml"));
    EXPECT_EQ(document->rig()->left.width, 800);
    EXPECT_EQ(document->tracks(), a.tracks);
    EXPECT_EQ(document->undoStack()->index(), steps);
    EXPECT_FALSE(actions->isModified());
    EXPECT_FALSE(document->isReadOnly());
  };

  // File > Open Calibration.
  EXPECT_FALSE(window->openCalibration(Path("small.yml")));
  QString text = TakeErrorText(window.get());
  EXPECT_TRUE(text.contains(cli_message)) << text.toStdString();
  EXPECT_TRUE(text.contains("Nothing was changed")) << text.toStdString();
  expect_unchanged();

  // The wizard's "Use it in the current project" (forced on: the wizard
  // leaves it unchecked for a rig that does not fit, calibration_wizard_test).
  CalibrationWizard* wizard = window->showCalibrationWizard();
  emit wizard->rigSaved(Path("small.yml"), true);
  text = TakeErrorText(window.get());
  EXPECT_TRUE(text.contains(cli_message)) << text.toStdString();
  expect_unchanged();
  wizard->close();

  // New Project with that rig is refused too.
  EXPECT_FALSE(window->openProject(Path("a/left"), Path("a/right"), Path("small.yml")));
  EXPECT_TRUE(TakeErrorText(window.get()).contains(cli_message));
  expect_unchanged();

  // A rig that fits: asked about the tracks, re-triangulated, one undo step.
  QString asked;
  AnswerNextModal([&asked](QWidget* modal) {
    asked = modal->objectName();
    modal->findChild<QPushButton*>("RetriangulateButton")->click();
  });
  ASSERT_TRUE(window->openCalibration(Path("scaled.yml")));
  EXPECT_EQ(asked, "RigTracksDialog");
  EXPECT_EQ(document->rigPath(), Path("scaled.yml"));
  EXPECT_EQ(document->undoStack()->index(), steps + 1);
  EXPECT_TRUE(actions->isModified());
  EXPECT_TRUE(window->isWindowModified());
  ASSERT_EQ(document->tracks().size(), a.tracks.size());
  for (const Track& track : a.tracks.tracks()) {
    const Track& moved = *document->tracks().Find(track.id);
    ASSERT_EQ(moved.points.size(), track.points.size());
    for (size_t i = 0; i < track.points.size(); ++i) {
      EXPECT_LT((moved.points[i].position - 1.1 * track.points[i].position).norm(), 1e-5);
      EXPECT_EQ(moved.points[i].left, track.points[i].left);
    }
  }
  document->undoStack()->undo();
  expect_unchanged();
  document->undoStack()->redo();
  EXPECT_EQ(document->rigPath(), Path("scaled.yml"));

  // Or cleared.
  ASSERT_TRUE(window->openCalibration(Path("a/rig.yml"), MainWindow::RigTracks::kClear));
  EXPECT_TRUE(document->tracks().empty());
  EXPECT_EQ(document->undoStack()->index(), steps + 2);
  document->undoStack()->undo();
  EXPECT_EQ(document->rigPath(), Path("scaled.yml"));
  EXPECT_EQ(document->tracks().size(), a.tracks.size());
}

// Issue 25, bad input: a project file whose rig does not fit its images
// opens with the error shown, read-only (edits, imports and runs refused)
// until a rig that fits replaces it.
TEST_F(ProjectGuiTest, AProjectWhoseRigDoesNotFitOpensReadOnly) {
  const GuiFixture a = MakeHelixFixture(6, 10, true);
  WriteFixtureFiles(a, Path("a"));
  WriteRig(ToPath(Path("small.yml")), SmallRig(a));
  Project project;
  project.left.path = ToPath(Path("a/left"));
  project.right.path = ToPath(Path("a/right"));
  project.rig = ToPath(Path("small.yml"));
  project.tracks = ToPath(Path("a/truth.csv"));
  project.left_detections = ToPath(Path("a/left.csv"));
  project.right_detections = ToPath(Path("a/right.csv"));
  WriteProject(ToPath(Path("bad.swarmproj")), project);

  auto window = NewWindow();
  window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
  Document* document = window->document();
  ASSERT_TRUE(window->projectActions()->openProjectFile(Path("bad.swarmproj")));
  const QString mismatch =
      "the left images '" + Path("a/left") + "' are 800x800 pixels but the rig expects 640x480";
  QString text = TakeErrorText(window.get());
  EXPECT_TRUE(text.contains("read-only")) << text.toStdString();
  EXPECT_TRUE(text.contains(mismatch)) << text.toStdString();
  EXPECT_TRUE(document->isReadOnly());
  EXPECT_EQ(document->tracks(), a.tracks) << "the data is shown";
  QLabel* banner = window->readOnlyBanner();
  EXPECT_FALSE(banner->isHidden());
  EXPECT_TRUE(banner->text().contains(mismatch)) << banner->text().toStdString();

  // Runs, imports and edits are refused and change nothing.
  EXPECT_FALSE(window->runActions()->reconstructWithDefaults());
  EXPECT_TRUE(TakeErrorText(window.get()).contains(mismatch));
  EXPECT_FALSE(window->runActions()->startDetection(DetectionOptions()));
  EXPECT_TRUE(TakeErrorText(window.get()).contains("read-only"));
  EXPECT_FALSE(window->runActions()->isRunning());
  WriteTracksCsv(ToPath(Path("other.csv")), TrackSet());
  EXPECT_FALSE(window->projectActions()->importTracks(Path("other.csv"), TracksFormat::kCsv));
  EXPECT_TRUE(TakeErrorText(window.get()).contains("read-only"));
  EXPECT_FALSE(window->openTracks(Path("other.csv")));
  EXPECT_TRUE(TakeErrorText(window.get()).contains("read-only"));
  document->setSelection({1});
  EXPECT_FALSE(window->editActions()->deleteSelected());
  for (QMessageBox* box : window->findChildren<QMessageBox*>("EditRefusedDialog")) {
    EXPECT_TRUE(box->text().contains("read-only")) << box->text().toStdString();
    box->close();
  }
  EXPECT_EQ(document->tracks(), a.tracks);
  EXPECT_EQ(document->undoStack()->count(), 0);

  // A rig that fits replaces it: writable again, in one undoable step.
  ASSERT_TRUE(window->openCalibration(Path("a/rig.yml"), MainWindow::RigTracks::kRetriangulate));
  EXPECT_FALSE(document->isReadOnly());
  EXPECT_TRUE(banner->isHidden());
  EXPECT_TRUE(window->editActions()->deleteSelected());
  EXPECT_EQ(document->tracks().size(), a.tracks.size() - 1);
  // Undo goes back to the rig that does not fit, and to read-only.
  document->undoStack()->undo();
  document->undoStack()->undo();
  EXPECT_TRUE(document->isReadOnly());
  EXPECT_FALSE(banner->isHidden());
}

// The real program: edit, autosave, SIGKILL, restart, restore.
TEST_F(ProjectGuiTest, RecoversTheEditsOfAKilledProcess) {
  const QString data_home = Path("xdg-data");
  const QString config_home = Path("xdg-config");
  WriteRig(ToPath(Path("rig.yml")), fixture_.rig);
  WriteTracksCsv(ToPath(Path("tracks.csv")), fixture_.tracks);
  Project project;
  project.rig = ToPath(Path("rig.yml"));
  project.tracks = ToPath(Path("tracks.csv"));
  WriteProject(ToPath(Path("small.swarmproj")), project);
  TrackSet edited = fixture_.tracks;
  edited.Remove(2);
  edited.Find(4)->label = "renamed";
  WriteTracksCsv(ToPath(Path("edited.csv")), edited);
  const auto files_before = FolderContents(dir_.path());

  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert("XDG_DATA_HOME", data_home);
  environment.insert("XDG_CONFIG_HOME", config_home);
  // A whole autosave: the tracks and, written after them, the recovery project
  // (a kill between the two would leave no project to recover from).
  auto find_recovery_tracks = [&data_home] {
    QDirIterator it(data_home, {"recovery.tracks.csv"}, QDir::Files, QDirIterator::Subdirectories);
    if (!it.hasNext()) return QString();
    const QString tracks = it.next();
    return QFileInfo::exists(QFileInfo(tracks).dir().filePath("recovery.swarmproj")) ? tracks
                                                                                     : QString();
  };

  QProcess first;
  first.setProcessEnvironment(environment);
  first.setProcessChannelMode(QProcess::ForwardedChannels);
  first.start(SWARMTRACK_EXECUTABLE,
              {"--project", Path("small.swarmproj"), "--import-tracks", Path("edited.csv"),
               "--autosave-interval", "200", "--restore-recovery", "no"});
  ASSERT_TRUE(first.waitForStarted(10000));
  QString recovery_tracks;
  for (int i = 0; i < 300 && recovery_tracks.isEmpty(); ++i) {
    QTest::qWait(100);
    recovery_tracks = find_recovery_tracks();
  }
  ASSERT_FALSE(recovery_tracks.isEmpty()) << "no autosave within 30 s";
  EXPECT_EQ(ReadTracksCsv(ToPath(recovery_tracks)), edited);
  first.kill();  // SIGKILL: no clean-up runs
  ASSERT_TRUE(first.waitForFinished(10000));
  EXPECT_EQ(first.exitStatus(), QProcess::CrashExit);
  EXPECT_TRUE(QFile::exists(recovery_tracks)) << "the crash left the recovery files";
  // The project's own files are as they were: autosave writes only the recovery folder.
  EXPECT_TRUE(files_before == FolderContents(dir_.path()));
  const Project recovery =
      ReadProject(ToPath(QFileInfo(recovery_tracks).dir().filePath("recovery.swarmproj")));
  EXPECT_EQ(recovery.recovery_of, ToPath(QFileInfo(Path("small.swarmproj")).absoluteFilePath()));

  QProcess second;
  second.setProcessEnvironment(environment);
  second.setProcessChannelMode(QProcess::ForwardedChannels);
  second.start(SWARMTRACK_EXECUTABLE,
               {"--restore-recovery", "yes", "--dump-tracks", Path("restored.csv")});
  ASSERT_TRUE(second.waitForFinished(60000));
  EXPECT_EQ(second.exitStatus(), QProcess::NormalExit);
  EXPECT_EQ(second.exitCode(), 0);
  EXPECT_EQ(ReadTracksCsv(ToPath(Path("restored.csv"))), edited);
  // Restored, then a clean exit: no recovery files are left.
  EXPECT_TRUE(find_recovery_tracks().isEmpty());
}

}  // namespace
}  // namespace swarmtrack

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SwarmTrackTests");
  QApplication::setApplicationName("ProjectGuiTest");
  // Recovery files of earlier runs of this test are not this run's.
  QDir(swarmtrack::ProjectActions::recoveryRoot()).removeRecursively();
  return RUN_ALL_TESTS();
}
