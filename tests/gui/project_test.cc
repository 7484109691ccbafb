// Project files, the unsaved-changes prompt, export/import and autosave with
// crash recovery, through the GUI's own code paths (ProjectActions, the
// dialogs, and the real swarmtrack binary for the killed-process test).
#include "core/project/project.h"

#include "app/export_dialog.h"
#include "app/main_window.h"
#include "app/project_actions.h"
#include "core/calibration/rig_io.h"
#include "core/project/options_json.h"
#include "core/tracks/tracks_csv.h"
#include "tests/gui/gui_fixture.h"
#include "widgets/document.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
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
#include <QUndoStack>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <functional>
#include <map>
#include <sys/resource.h>

namespace swarmtrack {
namespace {

std::string ToPath(const QString& path) { return QFile::encodeName(path).toStdString(); }

void WriteText(const QString& path, const std::string& text) {
  std::ofstream(ToPath(path), std::ios::binary) << text;
}

// Runs `answer` on the next modal dialog as soon as it shows.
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
